#include "GazeAnalysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace fivrs::sim {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

// Coordinates in which dispersion is measured.
struct Point {
  double u, v;
};

Point dispersionCoordinates(const GazeSample& s, const GazeAnalysisOptions& o) {
  if (o.dispersionUnit == GazeAnalysisOptions::DispersionUnit::Normalized) return {s.normX, s.normY};
  // Pinhole: the image spans the field of view, the view centre (0.5, 0.5) is straight ahead.
  const double tx = std::tan(o.fieldOfViewDeg[0] / (2 * kDegPerRad));
  const double ty = std::tan(o.fieldOfViewDeg[1] / (2 * kDegPerRad));
  return {kDegPerRad * std::atan((2 * s.normX - 1) * tx), kDegPerRad * std::atan((2 * s.normY - 1) * ty)};
}

struct Box {
  double u0 = std::numeric_limits<double>::infinity(), u1 = -std::numeric_limits<double>::infinity();
  double v0 = u0, v1 = u1;
  void add(const Point& p) {
    u0 = std::min(u0, p.u), u1 = std::max(u1, p.u);
    v0 = std::min(v0, p.v), v1 = std::max(v1, p.v);
  }
  double dispersion() const { return (u1 - u0) + (v1 - v0); }
};

std::vector<GazeSample> validSorted(std::vector<GazeSample> gaze, double minConfidence) {
  gaze.erase(std::remove_if(gaze.begin(), gaze.end(),
                            [&](const GazeSample& s) { return !(s.confidence >= minConfidence); }),
             gaze.end());
  std::stable_sort(gaze.begin(), gaze.end(), [](const GazeSample& a, const GazeSample& b) { return a.time < b.time; });
  return gaze;
}

Fixation makeFixation(const std::vector<GazeSample>& s, std::size_t first, std::size_t last, double dispersion) {
  Fixation f;
  f.start = s[first].time;
  f.duration = s[last].time - s[first].time;
  f.samples = last - first + 1;
  for (std::size_t k = first; k <= last; ++k) f.x += s[k].normX, f.y += s[k].normY;
  f.x /= double(f.samples);
  f.y /= double(f.samples);
  f.dispersion = dispersion;
  return f;
}

}  // namespace

double GazeMetrics::meanFixationS() const {
  if (fixations.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (const Fixation& f : fixations) sum += f.duration;
  return sum / double(fixations.size());
}

std::vector<Fixation> detectFixations(const std::vector<GazeSample>& gaze, const GazeAnalysisOptions& o) {
  const std::vector<GazeSample> s = validSorted(gaze, o.minConfidence);
  std::vector<Point> p(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) p[k] = dispersionCoordinates(s[k], o);
  std::vector<Fixation> out;
  std::size_t runStart = 0;
  // Runs without gaps: a fixation never spans a blink or a dropout.
  while (runStart < s.size()) {
    std::size_t runEnd = runStart + 1;
    while (runEnd < s.size() && s[runEnd].time - s[runEnd - 1].time <= o.maxGapS) ++runEnd;
    std::size_t i = runStart;
    while (i < runEnd) {
      // The smallest window starting at i that covers the minimum duration.
      std::size_t j = i;
      while (j < runEnd && s[j].time - s[i].time < o.minFixationS) ++j;
      if (j >= runEnd) break;
      Box box;
      for (std::size_t k = i; k <= j; ++k) box.add(p[k]);
      if (box.dispersion() > o.maxDispersion) {
        ++i;
        continue;
      }
      // Grow it while the points stay together.
      while (j + 1 < runEnd) {
        Box grown = box;
        grown.add(p[j + 1]);
        if (grown.dispersion() > o.maxDispersion) break;
        box = grown;
        ++j;
      }
      out.push_back(makeFixation(s, i, j, box.dispersion()));
      i = j + 1;
    }
    runStart = runEnd;
  }
  return out;
}

std::vector<Blink> detectBlinks(const std::vector<GazeSample>& gaze, const GazeAnalysisOptions& o) {
  std::vector<GazeSample> s = gaze;
  std::stable_sort(s.begin(), s.end(), [](const GazeSample& a, const GazeSample& b) { return a.time < b.time; });
  std::vector<Blink> out;
  bool seenConfident = false, inLow = false, gap = false;
  double lowStart = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const bool low = !(s[k].confidence >= o.blinkConfidence);
    if (k > 0 && s[k].time - s[k - 1].time > o.maxGapS) gap = true;
    if (low) {
      // A drop at the very start (no confident sample before it) cannot be told from a tracker
      // that is still finding the pupil.
      if (!inLow && seenConfident) inLow = true, gap = false, lowStart = s[k].time;
      continue;
    }
    if (inLow) {
      const double duration = s[k].time - lowStart;
      if (!gap && duration >= o.minBlinkS && duration <= o.maxBlinkS) out.push_back({lowStart, duration});
      inLow = false;
    }
    seenConfident = true;
  }
  return out;
}

std::vector<PupilSeries> pupilSeries(const std::vector<PupilSample>& pupil, const GazeAnalysisOptions& o) {
  std::map<int, std::vector<const PupilSample*>> byEye;
  for (const PupilSample& p : pupil)
    if (p.confidence >= o.minConfidence && std::isfinite(p.diameter)) byEye[p.eye].push_back(&p);
  std::vector<PupilSeries> out;
  for (auto& [eye, samples] : byEye) {
    std::stable_sort(samples.begin(), samples.end(), [](const PupilSample* a, const PupilSample* b) { return a->time < b->time; });
    PupilSeries series;
    series.eye = eye;
    // Millimetres and pixels never mix in one series: mm wins where there are any.
    series.millimetres = std::any_of(samples.begin(), samples.end(), [](const PupilSample* p) { return p->millimetres; });
    double sum = 0;
    for (const PupilSample* p : samples) {
      if (p->millimetres != series.millimetres) continue;
      series.time.push_back(p->time);
      series.diameter.push_back(p->diameter);
      sum += p->diameter;
    }
    series.mean = series.diameter.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / double(series.diameter.size());
    out.push_back(std::move(series));
  }
  return out;
}

std::vector<double> dwellPerSegment(const std::vector<GazeSample>& gaze, const GazeSegmentFunction& segmentAt,
                                    std::size_t segmentCount, const GazeAnalysisOptions& o) {
  std::vector<double> dwell(segmentCount, 0.0);
  if (!segmentAt) return dwell;
  const std::vector<GazeSample> s = validSorted(gaze, o.minConfidence);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const int segment = segmentAt(s[k].time, s[k].normX, s[k].normY);
    if (segment < 0 || std::size_t(segment) >= segmentCount) continue;
    dwell[std::size_t(segment)] += std::min(s[k + 1].time - s[k].time, o.maxGapS);
  }
  return dwell;
}

namespace {

// The segment most of samples [first, first + count) look at; ties to the one reached first.
int majoritySegment(const std::vector<GazeSample>& s, std::size_t first, std::size_t count,
                    const GazeSegmentFunction& segmentAt) {
  std::vector<std::pair<int, std::size_t>> votes;  // in the order first reached (few entries)
  for (std::size_t k = first; k < std::min(first + count, s.size()); ++k) {
    const int segment = segmentAt(s[k].time, s[k].normX, s[k].normY);
    auto it = std::find_if(votes.begin(), votes.end(), [&](const auto& v) { return v.first == segment; });
    if (it == votes.end()) votes.emplace_back(segment, 1);
    else ++it->second;
  }
  int best = -1;
  std::size_t most = 0;
  for (const auto& [segment, n] : votes)
    if (n > most) best = segment, most = n;
  return best;
}

}  // namespace

void assignFixationSegments(std::vector<Fixation>& fixations, const std::vector<GazeSample>& gaze,
                            const GazeSegmentFunction& segmentAt, const std::vector<std::string>& segmentNames,
                            const GazeAnalysisOptions& o) {
  if (!segmentAt) return;
  // The samples detectFixations worked on: a fixation is `samples` consecutive ones from `start`.
  const std::vector<GazeSample> s = validSorted(gaze, o.minConfidence);
  for (Fixation& f : fixations) {
    const auto first = std::lower_bound(s.begin(), s.end(), f.start,
                                        [](const GazeSample& a, double t) { return a.time < t; });
    f.segment = majoritySegment(s, std::size_t(first - s.begin()), f.samples, segmentAt);
    if (f.segment >= 0 && std::size_t(f.segment) < segmentNames.size()) f.segmentName = segmentNames[std::size_t(f.segment)];
    else f.segment = -1, f.segmentName.clear();
  }
}

GazeMetrics analyseGaze(std::vector<GazeSample> gaze, const std::vector<PupilSample>& pupil,
                        const GazeSegmentFunction& segmentAt, const std::vector<std::string>& segmentNames,
                        const GazeAnalysisOptions& o) {
  std::stable_sort(gaze.begin(), gaze.end(), [](const GazeSample& a, const GazeSample& b) { return a.time < b.time; });
  GazeMetrics m;
  m.samples = gaze.size();
  m.pupilSamples = pupil.size();
  m.validSamples = std::size_t(std::count_if(gaze.begin(), gaze.end(), [&](const GazeSample& s) { return s.confidence >= o.minConfidence; }));
  m.fixations = detectFixations(gaze, o);
  m.blinks = detectBlinks(gaze, o);
  m.pupils = pupilSeries(pupil, o);
  if (segmentAt) {
    assignFixationSegments(m.fixations, gaze, segmentAt, segmentNames, o);
    const std::vector<double> dwell = dwellPerSegment(gaze, segmentAt, segmentNames.size(), o);
    // Per name: two segments of one name (one per label layer, say) are one structure to a reader.
    for (std::size_t k = 0; k < dwell.size(); ++k) {
      if (!(dwell[k] > 0)) continue;
      auto it = std::find_if(m.dwellS.begin(), m.dwellS.end(), [&](const auto& d) { return d.first == segmentNames[k]; });
      if (it == m.dwellS.end()) m.dwellS.emplace_back(segmentNames[k], dwell[k]);
      else it->second += dwell[k];
    }
  }
  return m;
}

bool gazePixel(double normX, double normY, int width, int height, int* col, int* row) {
  if (width <= 0 || height <= 0 || !(normX >= 0 && normX <= 1 && normY >= 0 && normY <= 1)) return false;
  *col = std::min(width - 1, int(normX * width));
  *row = std::min(height - 1, int((1.0 - normY) * height));
  return true;
}

GazeSegmentFunction sampleSegmentFunction(const std::vector<GazeSample>& gaze, const std::vector<int>& segment) {
  struct Entry {
    double time, x, y;
    int segment;
  };
  auto table = std::make_shared<std::vector<Entry>>();
  for (std::size_t k = 0; k < std::min(gaze.size(), segment.size()); ++k)
    table->push_back({gaze[k].time, gaze[k].normX, gaze[k].normY, segment[k]});
  std::stable_sort(table->begin(), table->end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  return [table](double t, double x, double y) {
    auto it = std::lower_bound(table->begin(), table->end(), t, [](const Entry& e, double v) { return e.time < v; });
    for (; it != table->end() && it->time == t; ++it)
      if (it->x == x && it->y == y) return it->segment;
    return -1;
  };
}

LabelImageSegmentMap::LabelImageSegmentMap(std::unordered_map<uint32_t, int> lookup) : lookup_(std::move(lookup)) {}

void LabelImageSegmentMap::addFrame(double time, LabelImage image) {
  if (image.width <= 0 || image.height <= 0 || image.labels.size() != std::size_t(image.width) * std::size_t(image.height))
    return;  // not an image: nothing can be looked up in it
  frames_.push_back({time, std::move(image)});
}

void LabelImageSegmentMap::dropBefore(double time) {
  std::size_t keep = 0;  // index of the frame that applies at `time`
  while (keep + 1 < frames_.size() && frames_[keep + 1].time <= time) ++keep;
  frames_.erase(frames_.begin(), frames_.begin() + std::ptrdiff_t(keep));
}

int LabelImageSegmentMap::segmentAt(double time, double normX, double normY) const {
  if (frames_.empty() || !std::isfinite(normX) || !std::isfinite(normY)) return -1;
  // The newest frame at or before `time`.
  auto it = std::upper_bound(frames_.begin(), frames_.end(), time, [](double t, const Frame& f) { return t < f.time; });
  const LabelImage& image = (it == frames_.begin() ? it : std::prev(it))->image;
  int col = 0, row = 0;
  if (!gazePixel(normX, normY, image.width, image.height, &col, &row)) return -1;  // gaze beyond the image
  const auto found = lookup_.find(image.labels[std::size_t(row) * std::size_t(image.width) + std::size_t(col)]);
  return found == lookup_.end() ? -1 : found->second;
}

GazeSegmentFunction LabelImageSegmentMap::function() const {
  return [this](double t, double x, double y) { return segmentAt(t, x, y); };
}

}  // namespace fivrs::sim
