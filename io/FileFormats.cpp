#include "FileFormats.h"

#include <cctype>
#include <filesystem>

#include "io/adf/AdfStorage.h"
#include "DicomSegLoading.h"
#include "io/dicom/DicomReader.h"
#include "io/nifti/NiftiStorage.h"
#include "io/nrrd/NrrdReader.h"
#include "io/nrrd/NrrdWriter.h"

namespace fivrs {
namespace {

std::vector<FileFormat> makeFormats() {
  std::vector<FileFormat> f(5);
  // Slicer's segmentation first: its ending contains ".nrrd".
  f[0].name = "seg.nrrd";
  f[0].description = "3D Slicer segmentation";
  f[0].endings = f[0].writeEndings = {".seg.nrrd"};
  f[0].holdsSegmentations = true;
  f[0].read = [](const std::string& p, const LoadOptions&) { return readNrrd(p); };
  f[0].writes = FormatContents::Segmentation;
  f[0].write = [](const Dataset& d, const std::string& p, std::string* e) { return writeSegNrrd(d, p, e); };

  f[1].name = "nrrd";
  f[1].description = "NRRD image";
  f[1].endings = {".nrrd", ".nhdr"};
  f[1].writeEndings = {".nrrd"};
  f[1].holdsSegmentations = true;  // a label map
  f[1].read = f[0].read;
  f[1].write = [](const Dataset& d, const std::string& p, std::string* e) { return writeNrrd(*d.image, p, e); };

  f[2].name = "nifti";
  f[2].description = "NIfTI image";
  f[2].endings = f[2].writeEndings = {".nii.gz", ".nii"};
  f[2].read = [](const std::string& p, const LoadOptions&) { return readNifti(p); };
  f[2].write = [](const Dataset& d, const std::string& p, std::string* e) { return writeNifti(*d.image, p, e); };

  f[3].name = "adf-png";
  f[3].description = "FIVRS/AMBF volume";
  f[3].endings = f[3].writeEndings = {".yaml", ".yml"};
  f[3].holdsSegmentations = true;
  f[3].read = [](const std::string& p, const LoadOptions&) { return readAdf(p); };
  f[3].writes = FormatContents::Segmentation;
  f[3].write = [](const Dataset& d, const std::string& p, std::string* e) { return writeAdf(d, p, e); };

  // DICOM by content: files with or without the .dcm ending or a preamble, folders, DICOMDIRs.
  f[4].name = "dicom";
  f[4].description = "DICOM";
  f[4].extraPatterns = {"*.dcm", "DICOMDIR"};
  f[4].holdsSegmentations = true;  // DICOM SEG objects
  f[4].sniff = looksLikeDicom;
  f[4].read = readDicomWithSegmentations;
  return f;
}

std::string lowerFileName(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

bool endsWith(const std::string& name, const std::string& ending) {
  return name.size() >= ending.size() && name.compare(name.size() - ending.size(), std::string::npos, ending) == 0;
}

const FileFormat* byEnding(const std::string& path, std::vector<std::string> FileFormat::*endings) {
  const std::string name = lowerFileName(path);
  for (const FileFormat& f : fileFormats())
    for (const std::string& e : f.*endings)
      if (endsWith(name, e)) return &f;
  return nullptr;
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

}  // namespace

const std::vector<FileFormat>& fileFormats() {
  static const std::vector<FileFormat> formats = makeFormats();
  return formats;
}

const FileFormat* formatForReading(const std::string& path) {
  if (const FileFormat* f = byEnding(path, &FileFormat::endings)) return f;
  for (const FileFormat& f : fileFormats())
    if (f.sniff && f.sniff(path)) return &f;
  return nullptr;
}

const FileFormat* formatForWriting(const std::string& path) { return byEnding(path, &FileFormat::writeEndings); }

std::string readablePatterns(bool segmentationsOnly) {
  std::vector<std::string> patterns;
  for (const FileFormat& f : fileFormats()) {
    if (segmentationsOnly && !f.holdsSegmentations) continue;
    for (const std::string& e : f.endings) patterns.push_back("*" + e);
    for (const std::string& p : f.extraPatterns) patterns.push_back(p);
  }
  return join(patterns, " ");
}

std::string writeFilters(FormatContents contents) {
  std::vector<std::string> filters;
  for (const FileFormat& f : fileFormats()) {
    if (f.writeEndings.empty() || f.writes != contents) continue;
    std::vector<std::string> patterns;
    for (const std::string& e : f.writeEndings) patterns.push_back("*" + e);
    filters.push_back(f.description + " (" + join(patterns, " ") + ")");
  }
  return join(filters, ";;");
}

namespace {
// The endings written, of the formats that store `only` (null: all).
std::string endingsWritten(const FormatContents* only) {
  std::vector<std::string> endings;
  for (const FileFormat& f : fileFormats())
    if (!only || f.writes == *only) endings.insert(endings.end(), f.writeEndings.begin(), f.writeEndings.end());
  return join(endings, ", ");
}
}  // namespace

std::string writableEndings(FormatContents contents) { return endingsWritten(&contents); }
std::string writableEndings() { return endingsWritten(nullptr); }

std::string readableFormats() {
  std::vector<std::string> names;
  for (const FileFormat& f : fileFormats()) {
    if (f.endings.empty()) names.push_back(f.description);
    for (const std::string& e : f.endings) names.push_back(e);
  }
  return join(names, ", ");
}

}  // namespace fivrs
