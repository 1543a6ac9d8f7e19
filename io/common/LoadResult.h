#pragma once
// What every reader returns, and the options a load takes: the readers (io/nrrd, io/dicom...)
// produce these, io/DataSource picks the reader. Kept here so the readers depend on no front.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Dataset.h"

namespace fivrs {

// An input that was found but is not a volume (a report, a single radial slice...).
struct RejectedInput {
  std::string id;
  int files = 0;
  std::string reason;
};

struct LoadResult {
  std::string path;
  std::string format;  // INTERFACES.md: dicom, nrrd, seg.nrrd, nifti, adf-png, demo
  std::vector<std::shared_ptr<Dataset>> datasets;
  std::vector<RejectedInput> rejected;
  // Set when nothing could be loaded: "<what is wrong>, <which file>, <what to do>".
  std::string error;
  bool ok() const { return error.empty() && !datasets.empty(); }
};

struct LoadOptions {
  std::string seriesUid;  // pick one DICOM series
  // Called now and then from the loading thread with the fraction done (0..1) and what is being
  // read. Returning false cancels: the reader stops and the result's error says "cancelled".
  std::function<bool(double fraction, const std::string& stage)> progress;
};

}  // namespace fivrs
