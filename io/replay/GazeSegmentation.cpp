#include "GazeSegmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "io/recording/Hdf5Util.h"
#include "io/recording/RecordingFileReader.h"
#include "io/recording/RecordingSchema.h"
#include "core/CameraFrame.h"

namespace fivrs::recording {

namespace {

const std::string kSegmPath = std::string(kVisionGroup) + "/" + column::kSegmentationImage;
const std::string kTimePath = std::string(kVisionGroup) + "/" + column::kVisionTime;

std::string colourText(uint32_t key) {
  return "(" + std::to_string(key >> 16) + ", " + std::to_string((key >> 8) & 255) + ", " + std::to_string(key & 255) + ")";
}

uint8_t channel(double v) { return uint8_t(std::lround(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0) * 255.0)); }

// One file's segmentation frames: the rows of segm that have a time.
struct FileFrames {
  std::string path;
  int width = 0, height = 0;
};

struct FrameRef {
  double time;
  std::size_t file;  // index into the FileFrames
  hsize_t row;
};

// segm's shape (N, H, W, 3) and the number of rows that can be matched to `time`; throws
// std::runtime_error when segm is not such an image stack.
hsize_t matchedRows(const H5::H5File& f, FileFrames& out, std::vector<double>& time, std::vector<std::string>& notes) {
  const H5::DataSet segm = f.openDataSet(kSegmPath);
  const H5::DataSpace space = segm.getSpace();
  hsize_t dims[4] = {0, 0, 0, 0};
  if (space.getSimpleExtentNdims() == 4) space.getSimpleExtentDims(dims);
  if (segm.getTypeClass() != H5T_INTEGER || dims[1] == 0 || dims[2] == 0 || dims[3] != 3)
    throw std::runtime_error("segm is not (N, H, W, 3) integers");
  out.height = int(dims[1]);
  out.width = int(dims[2]);
  if (dims[0] == 0) return 0;  // the segmentation camera was off
  const H5::DataSet t = f.openDataSet(kTimePath);
  const H5::DataSpace tspace = t.getSpace();
  hsize_t n = 0;
  if (tspace.getSimpleExtentNdims() != 1) throw std::runtime_error("vision time is not (N)");
  tspace.getSimpleExtentDims(&n);
  time.resize(std::size_t(n));
  if (n > 0) t.read(time.data(), H5::PredType::NATIVE_DOUBLE);
  // segm is written before time for each frame, so a kill between the two leaves segm one row
  // longer: that row has no time and is not used. Fewer segm rows than times means frames
  // without segmentation among frames with it, which cannot be matched row by row.
  if (dims[0] < n) {
    notes.push_back(out.path + ": segm has " + std::to_string(dims[0]) + " frames for " + std::to_string(n) +
                    " frame times; they cannot be matched, so the file's segmentation is not used");
    return 0;
  }
  return n;
}

// Every segmentation frame of the files, by time.
std::vector<FrameRef> listFrames(const std::vector<std::string>& files, std::vector<FileFrames>& fileFrames,
                                 std::vector<std::string>& notes) {
  std::vector<FrameRef> frames;
  for (const std::string& path : files) {
    FileFrames ff;
    ff.path = path;
    std::vector<double> time;
    hsize_t rows = 0;
    try {
      bool interrupted = false;  // the reader has said so already
      const H5::H5File f = openRecordingFile(path, &interrupted);
      if (!pathExists(f, kSegmPath)) continue;  // no cameras recorded
      rows = matchedRows(f, ff, time, notes);
    } catch (const H5::Exception& e) {
      notes.push_back(path + ": segmentation frames unreadable (" + hdf5ErrorText(e) + "); not used");
      continue;
    } catch (const std::runtime_error& e) {
      notes.push_back(path + ": " + e.what() + "; its segmentation is not used");
      continue;
    }
    for (hsize_t r = 0; r < rows; ++r)
      if (std::isfinite(time[r])) frames.push_back({time[r], fileFrames.size(), r});
    fileFrames.push_back(std::move(ff));
  }
  std::stable_sort(frames.begin(), frames.end(), [](const FrameRef& a, const FrameRef& b) { return a.time < b.time; });
  return frames;
}

// Index of the frame nearest to `t` (the earlier one on a tie), or frames.size() when none is
// within `reach`.
std::size_t nearestFrame(const std::vector<FrameRef>& frames, double t, double reach) {
  const auto after = std::lower_bound(frames.begin(), frames.end(), t, [](const FrameRef& f, double v) { return f.time < v; });
  std::size_t best = frames.size();
  double distance = reach;
  if (after != frames.end() && after->time - t <= distance)
    best = std::size_t(after - frames.begin()), distance = after->time - t;
  if (after != frames.begin() && t - std::prev(after)->time <= distance) best = std::size_t(after - frames.begin()) - 1;
  return best;
}

// Row `row` of segm (H x W x 3) into `image`; false (HDF5's reason in *why) when it cannot be
// read, e.g. a chunk a kill left unwritten.
bool readFrame(const H5::DataSet& segm, hsize_t row, const FileFrames& ff, std::vector<uint8_t>& image, std::string* why) {
  const hsize_t h = hsize_t(ff.height), w = hsize_t(ff.width);
  image.resize(std::size_t(h * w * 3));
  const hsize_t start[4] = {row, 0, 0, 0}, count[4] = {1, h, w, 3};
  try {
    H5::DataSpace fs = segm.getSpace();
    fs.selectHyperslab(H5S_SELECT_SET, count, start);
    segm.read(image.data(), H5::PredType::NATIVE_UINT8, H5::DataSpace(4, count), fs);
    return true;
  } catch (const H5::Exception& e) {
    *why = hdf5ErrorText(e);
    return false;
  }
}

int segmentOfPixel(const std::vector<uint8_t>& image, const FileFrames& ff, const sim::GazeSample& s,
                   const SegmentColours& colours) {
  int col = 0, row = 0;
  if (!sim::gazePixel(s.normX, s.normY, ff.width, ff.height, &col, &row)) return -1;
  const uint8_t* p = &image[(std::size_t(row) * std::size_t(ff.width) + std::size_t(col)) * 3];
  const auto found = colours.lookup.find(sim::packRgb(p[0], p[1], p[2]));
  return found == colours.lookup.end() ? -1 : found->second;
}

// Reads the frames the samples need, file by file (each file opened once), and looks up each
// sample's pixel. `requests` pairs a frame index with a sample index, sorted by frame.
void lookUp(const std::vector<FrameRef>& frames, const std::vector<FileFrames>& files,
            const std::vector<std::pair<std::size_t, std::size_t>>& requests, const std::vector<sim::GazeSample>& gaze,
            const SegmentColours& colours, GazeSegments& out) {
  std::vector<uint8_t> image;
  std::size_t q = 0;
  while (q < requests.size()) {
    const std::size_t file = frames[requests[q].first].file;
    const FileFrames& ff = files[file];
    std::size_t end = q;
    while (end < requests.size() && frames[requests[end].first].file == file) ++end;
    std::size_t failed = 0;
    std::string why;
    try {
      bool interrupted = false;
      const H5::H5File f = openRecordingFile(ff.path, &interrupted);
      const H5::DataSet segm = f.openDataSet(kSegmPath);
      for (std::size_t k = q; k < end;) {
        const std::size_t index = requests[k].first;
        const bool read = readFrame(segm, frames[index].row, ff, image, &why);
        out.framesRead += read;
        failed += !read;
        for (; k < end && requests[k].first == index; ++k)
          if (read) out.segment[requests[k].second] = segmentOfPixel(image, ff, gaze[requests[k].second], colours);
      }
    } catch (const H5::Exception& e) {
      failed = end - q, why = hdf5ErrorText(e);
    } catch (const std::runtime_error& e) {
      failed = end - q, why = e.what();
    }
    if (failed > 0)
      out.notes.push_back(ff.path + ": segmentation frames unreadable (" + why + "); gaze on them has no segment");
    q = end;
  }
}

}  // namespace

uint32_t segmentColourKey(const Color& c) { return sim::packRgb(channel(c.r), channel(c.g), channel(c.b)); }

SegmentColours segmentColours(const std::vector<SegmentInfo>& segments) {
  std::map<uint32_t, std::vector<int>> byColour;  // ordered: notes come out the same every time
  for (std::size_t k = 0; k < segments.size(); ++k) byColour[segmentColourKey(segments[k].colour)].push_back(int(k));
  SegmentColours out;
  for (const auto& [key, indices] : byColour) {
    if (key == 0) {
      for (int k : indices)
        out.notes.push_back("segment '" + segments[std::size_t(k)].name +
                            "' is black, the segmentation camera's background: gaze on it counts as no segment");
      continue;
    }
    if (key == sim::packRgb(kDrillSegmentationRgb[0], kDrillSegmentationRgb[1], kDrillSegmentationRgb[2])) {
      for (int k : indices)
        out.notes.push_back("segment '" + segments[std::size_t(k)].name + "' has the drill's colour " + colourText(key) +
                            " in the segmentation camera: gaze on it counts as no segment");
      continue;
    }
    if (indices.size() > 1) {
      std::string names;
      for (int k : indices) names += (names.empty() ? "'" : ", '") + segments[std::size_t(k)].name + "'";
      out.notes.push_back("segments " + names + " share the colour " + colourText(key) +
                          ": gaze on it counts for none of them");
      continue;
    }
    out.lookup.emplace(key, indices.front());
  }
  return out;
}

GazeSegments segmentGaze(const std::vector<std::string>& files, const std::vector<SegmentInfo>& segments,
                         const std::vector<sim::GazeSample>& gaze, double maxFrameDistanceS) {
  QuietHdf5Errors quiet;
  GazeSegments out;
  out.segment.assign(gaze.size(), -1);
  if (gaze.empty()) return out;
  std::vector<FileFrames> fileFrames;
  const std::vector<FrameRef> frames = listFrames(files, fileFrames, out.notes);
  out.frames = frames.size();
  if (frames.empty()) {
    out.notes.push_back("no segmentation camera frames in the recording: fixations have no segment, no dwell time");
    return out;
  }
  SegmentColours colours = segmentColours(segments);
  out.notes.insert(out.notes.end(), colours.notes.begin(), colours.notes.end());

  std::vector<std::pair<std::size_t, std::size_t>> requests;  // (frame, sample)
  for (std::size_t k = 0; k < gaze.size(); ++k) {
    int col = 0, row = 0;
    if (!sim::gazePixel(gaze[k].normX, gaze[k].normY, 1, 1, &col, &row)) continue;  // beyond any image: no frame needed
    const std::size_t f = nearestFrame(frames, gaze[k].time, maxFrameDistanceS);
    if (f == frames.size()) ++out.withoutFrame;
    else requests.emplace_back(f, k);
  }
  std::stable_sort(requests.begin(), requests.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  lookUp(frames, fileFrames, requests, gaze, colours, out);
  if (out.withoutFrame > 0) {
    char reach[32];
    std::snprintf(reach, sizeof reach, "%g", maxFrameDistanceS);
    out.notes.push_back(std::to_string(out.withoutFrame) + " of " + std::to_string(gaze.size()) +
                        " gaze samples are more than " + reach + " s from any segmentation frame: no segment");
  }
  return out;
}

}  // namespace fivrs::recording
