#pragma once
// The one registry of file formats: each format's name (INTERFACES.md), its file endings, how a
// path without one is recognised, and how it is read and written. Loading (DataSource.h), writing
// (DatasetWriter.h), the command line's messages and the workstation's file dialogs all take what
// they need from here, so a new format is one entry.
#include <functional>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "io/common/LoadResult.h"

namespace fivrs {

enum class FormatContents { Image, Segmentation };

struct FileFormat {
  std::string name;         // INTERFACES.md format name: "seg.nrrd", "nrrd", "nifti", "adf-png", "dicom"
  std::string description;  // for dialogs and messages: "3D Slicer segmentation"
  std::vector<std::string> endings;       // what it reads, lower case: ".seg.nrrd"
  std::vector<std::string> writeEndings;  // what it writes (a subset of endings; empty: not writable)
  std::vector<std::string> extraPatterns;  // more for an open dialog: "*.dcm", "DICOMDIR"
  bool holdsSegmentations = false;         // a label map or segmentation can come in it
  // Recognises a path that no ending names (a DICOM file or folder); null: by ending only.
  std::function<bool(const std::string& path)> sniff;
  std::function<LoadResult(const std::string& path, const LoadOptions& options)> read;
  FormatContents writes = FormatContents::Image;  // what write() stores
  std::function<bool(const Dataset& dataset, const std::string& path, std::string* error)> write;
};

// In the order endings are tried: a longer ending that contains a shorter one comes first.
const std::vector<FileFormat>& fileFormats();

// The format that reads `path`: by its ending (case-insensitive, ".seg.nrrd" before ".nrrd"),
// else the first whose sniffer knows it. Null when none does.
const FileFormat* formatForReading(const std::string& path);
// The format that writes to `path` by its ending; null when none.
const FileFormat* formatForWriting(const std::string& path);

// "*.nrrd *.nhdr ... DICOMDIR": what an open dialog offers (segmentationsOnly: the formats that
// can hold a segmentation).
std::string readablePatterns(bool segmentationsOnly = false);
// "3D Slicer segmentation (*.seg.nrrd);;FIVRS/AMBF volume (*.yaml)": a save dialog's filters.
std::string writeFilters(FormatContents contents);
// ".seg.nrrd, .nrrd, .nii.gz, .nii, .yaml": the endings written, for messages.
std::string writableEndings(FormatContents contents);
std::string writableEndings();
// "DICOM, .seg.nrrd, .nrrd, ...": what can be read, for messages.
std::string readableFormats();

}  // namespace fivrs
