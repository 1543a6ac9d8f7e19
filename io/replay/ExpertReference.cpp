#include "ExpertReference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "ReplayCarving.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/recording/SessionReader.h"

namespace fivrs::recording {

namespace {

// "171x171x169 voxels of 0.2877 x 0.2877 x 0.2869 mm at (0, 0, 0)": enough to see which part differs.
std::string describeGrid(const ImageGeometry& g) {
  char text[200];
  std::snprintf(text, sizeof text, "%dx%dx%d voxels of %.4g x %.4g x %.4g mm at (%.4g, %.4g, %.4g)", g.dims[0],
                g.dims[1], g.dims[2], g.spacing[0], g.spacing[1], g.spacing[2], g.origin[0], g.origin[1], g.origin[2]);
  return text;
}

}  // namespace

void ExpertReferenceBuilder::add(const Recording& rec, const std::string& source) {
  if (!frequency_) {
    frequency_ = std::make_unique<sim::RemovalFrequency>(rec.meta.geometry);
    firstSource_ = source;
    anatomy_ = rec.meta.anatomy;
    anatomySha256_ = rec.meta.anatomySha256;
  } else if (rec.meta.anatomySha256 != anatomySha256_) {
    throw std::runtime_error(source + ": recorded on the anatomy " + rec.meta.anatomy + " (SHA-256 " +
                             rec.meta.anatomySha256.substr(0, 12) + "...), not on " + anatomy_ + " (SHA-256 " +
                             anatomySha256_.substr(0, 12) + "...) as " + firstSource_ +
                             "; a reference is built from recordings of one anatomy");
  } else if (!rec.meta.geometry.sameGrid(frequency_->geometry())) {
    throw std::runtime_error(source + ": recorded on a grid of " + describeGrid(rec.meta.geometry) + ", " +
                             firstSource_ + " on " + describeGrid(frequency_->geometry()) +
                             "; a reference is built from recordings on one grid");
  }
  frequency_->add(removedMaskAt(rec, frequency_->geometry()));
}

std::shared_ptr<Volume> ExpertReferenceBuilder::reference() const {
  if (!frequency_) throw std::logic_error("an expert reference needs at least one recording");
  auto volume = std::make_shared<Volume>(frequency_->geometry(), ScalarType::Float32);
  frequency_->fractionsInto(volume->data<float>());
  return volume;
}

std::shared_ptr<Volume> buildExpertReference(const std::vector<std::string>& paths, std::vector<std::string>* warnings) {
  if (paths.empty()) throw std::runtime_error("an expert reference needs at least one recording");
  ExpertReferenceBuilder builder;
  for (const std::string& path : paths) {
    // One recording in memory at a time; readRecording's errors already start with the path.
    const Recording rec = readRecording(path);
    if (warnings)
      for (const std::string& w : rec.warnings) warnings->push_back(path + ": " + w);
    builder.add(rec, path);
  }
  return builder.reference();
}

std::string expertReferencePathProblem(const std::string& path) {
  const auto endsWith = [&](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (endsWith(".nrrd") && !endsWith(".seg.nrrd")) return {};
  return "'" + path + "': an expert reference is written as a plain .nrrd file (float32 fractions); name it EXPERT.nrrd";
}

bool saveExpertReference(const std::shared_ptr<Volume>& reference, const std::string& path, std::string* error) {
  if (const std::string problem = expertReferencePathProblem(path); !problem.empty()) {
    if (error) *error = problem;
    return false;
  }
  Dataset d;
  d.name = "expert reference";
  d.image = reference;  // shared, not copied: a 512^3 reference is half a gigabyte
  return writeDataset(d, path, error);
}

std::shared_ptr<Volume> loadExpertReference(const std::string& path) {
  const LoadResult loaded = loadDataSource(path);
  if (!loaded.ok()) throw std::runtime_error(loaded.error);
  const auto notReference = [&](const std::string& why) {
    return std::runtime_error(path + ": not an expert reference (" + why +
                              "); make one with fivrs-cli reference REC... --out EXPERT.nrrd");
  };
  if (loaded.datasets.size() != 1) throw notReference("it holds " + std::to_string(loaded.datasets.size()) + " volumes");
  const std::shared_ptr<Volume> image = loaded.datasets.front()->image;
  if (!image || image->scalarType() != ScalarType::Float32)
    throw notReference(std::string("its voxels are ") + (image ? scalarTypeName(image->scalarType()) : "missing") +
                       ", a reference holds float32 fractions");
  const float* v = image->data<float>();
  for (std::size_t n = 0; n < image->voxelCount(); ++n)
    if (!(v[n] >= 0.0f && v[n] <= 1.0f))  // NaN fails too
      throw notReference("voxel " + std::to_string(n) + " holds " + std::to_string(v[n]) +
                         ", a fraction of recordings lies in 0..1");
  return image;
}

sim::FinalProductScore finalProductOf(const Recording& rec, const Volume& reference, const std::string& referenceName) {
  if (!reference.geometry().sameGrid(rec.meta.geometry))
    throw std::runtime_error(referenceName + ": the reference lies on a grid of " + describeGrid(reference.geometry()) +
                             ", the recording's anatomy on " + describeGrid(rec.meta.geometry) +
                             "; use a reference built from recordings of this anatomy");
  const float* f = reference.data<float>();
  if (!f) throw std::runtime_error(referenceName + ": not an expert reference (its voxels are not float32)");
  sim::FinalProductScore score =
      sim::scoreCavity(removedMaskAt(rec, rec.meta.geometry), f, reference.voxelCount(), rec.meta.geometry);
  const CriticalDistanceSeries& cd = rec.criticalDistance;
  for (const SegmentInfo& s : rec.meta.segments) {
    if (!s.critical) continue;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < cd.segments.size(); ++c)
      if (cd.segments[c] == s.name)
        for (std::size_t r = 0; r < cd.time.size(); ++r) best = std::min(best, double(cd.at(r, c)));
    if (std::isfinite(best))
      score.closestCriticalMm.emplace_back(s.name, best);
    else
      score.notes.push_back(s.name + ": left out of closest_critical_mm, the recording has no distances to it" +
                            std::string(cd.segments.empty() ? " (it has no critical_distance group)" : ""));
  }
  return score;
}

}  // namespace fivrs::recording
