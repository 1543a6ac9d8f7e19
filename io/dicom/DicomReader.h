#pragma once
// DICOM import: a file, a folder (scanned recursively, once) or a DICOMDIR -> volumes.
//
// Pipeline: DicomScanner (headers, two threads) -> SeriesGrouper (series and sub-volumes) ->
// SliceGeometry (order, grid, geometry warnings) -> PixelDecoder (pixels straight into the
// volume, two threads). See those headers for the policies; warning codes are INTERFACES.md's
// (irregular-spacing, missing-slices, gantry-tilt, oblique, duplicate-position, mixed-series,
// truncated, unsupported-transfer-syntax, rescaled, no-geometry) plus `monochrome1` and
// `decode-failed`.
//
// Privacy: patient name and ID are read only for the browser listing (DicomSeriesInfo); a
// Dataset's name and description are built from series/study descriptions, modality and series
// number, so nothing that is saved or recorded later carries them.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "io/common/LoadResult.h"

namespace fivrs {

// A folder, a DICOMDIR, a *.dcm file, or a file with "DICM" at offset 128 or a plausible bare
// data set at its start. A folder counts when one of its first files looks like DICOM.
bool looksLikeDicom(const std::string& path);

// Loads every volume `path` holds (format "dicom"); options.seriesUid picks one series (or one
// part "<uid>#<n>" of a split series); an unknown UID is an error that lists the UIDs present.
// Non-volumes (reports, files without pixels, localizers, unreadable files) go to `rejected`.
LoadResult readDicom(const std::string& path, const LoadOptions& options);

// One series as the DICOM browser lists it (headers only, nothing decoded).
struct DicomSeriesInfo {
  std::string patientName, patientId;  // shown in the browser only; never copied into a Dataset
  std::string studyUid, studyDate, studyDescription;  // the browser groups series by studyUid
  std::string seriesUid;  // what LoadOptions::seriesUid takes
  std::string modality, description, seriesNumber;
  int images = 0;  // frames in the volume (files x frames)
  std::vector<std::string> dims;  // "256x256x20" per volume the series will become
  std::vector<Warning> warnings;  // geometry warnings known from the headers
  bool loadable = true;           // false: listed as rejected (reason in warnings)
};

// Scans headers only and lists the series, for a browser to pick from. `cancel` (may be null)
// stops the scan; `progress(done, total)` is called after each file, possibly from a worker
// thread. Returns an empty list with *error set when the path cannot be read at all.
std::vector<DicomSeriesInfo> scanDicomSeries(
    const std::string& path, const std::atomic<bool>* cancel = nullptr,
    const std::function<void(int done, int total)>& progress = {}, std::string* error = nullptr);

}  // namespace fivrs
