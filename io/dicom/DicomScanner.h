#pragma once
// Finds the DICOM files a path names and reads each one's header exactly once.
//
// A path is a file, a folder (walked recursively) or a DICOMDIR (the files its records
// reference). Headers are read with DCMTK and large values (pixels, big private blobs) are left
// on disk (maxReadLength), and parsing stops after PixelData (see DicomLibraries.h), so a
// header read costs about the same whatever the file's size. Files without the DICOM preamble
// and meta header (bare data sets, as old scanners and some PACS exports write them) are read
// too: the transfer syntax is then guessed from the first bytes.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "DicomTypes.h"

namespace fivrs::dicom {

class DicomScanner {
 public:
  // Called after each file with (files done, files total); calls are serialized but may come
  // from a worker thread.
  using Progress = std::function<void(int done, int total)>;

  // Lists the files `path` names. A folder yields every regular file below it (sorted, so
  // results do not depend on the file system's order); a DICOMDIR yields the files it
  // references (missing ones too: reading them reports the problem). False with *error set
  // when the path cannot be listed.
  static bool collectFiles(const std::string& path, std::vector<std::string>* files,
                           std::string* error);

  // Whether the first bytes of a file look like DICOM: "DICM" at offset 128, or a bare data
  // set starting with a plausible group 0002/0008 element (little or big endian).
  static bool sniff(const std::string& path);

  // Reads one file's header (never throws; problems end up in DicomFile::error). With
  // keepDataset the parsed header stays in DicomFile::dataset for the decoder.
  static DicomFile readHeader(const std::string& path, bool keepDataset = false);

  // Reads all headers, `threads` at a time. Stops early (remaining entries get an error) when
  // *cancel becomes true. Parsed headers are kept for the decoder (about 20-50 KB each) when
  // keepDatasets is set and there are at most kKeepDatasetsUpTo files; larger scans parse each
  // file again when its pixels are read, so memory stays bounded.
  static std::vector<DicomFile> readHeaders(const std::vector<std::string>& files, int threads,
                                            const std::atomic<bool>* cancel = nullptr,
                                            const Progress& progress = {},
                                            bool keepDatasets = false);
  static constexpr std::size_t kKeepDatasetsUpTo = 3000;
};

}  // namespace fivrs::dicom
