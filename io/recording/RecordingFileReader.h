#pragma once
// One batch file read into a Recording (appended), with its /metadata. Internal to the reader.
#include <H5Cpp.h>

#include <string>

#include "MetadataIo.h"
#include "Recording.h"

namespace fivrs::recording {

// Opens read-only; a file whose writer was killed (SWMR-write flag still set) is opened in SWMR
// read mode, and *interrupted says so. Throws std::runtime_error "<path>: ...".
H5::H5File openRecordingFile(const std::string& path, bool* interrupted);

// Appends the file's rows to `out` (not meta, files or warnings). `meta` resolves segment
// indices. Columns of a group that differ in length (a file cut by a kill between the writes of
// one group) are read up to the shortest, with a warning. Throws std::runtime_error "<path>: ...".
void readFileRows(const H5::H5File& file, const std::string& path, const RecordingMetadata& meta, Recording& out);

}  // namespace fivrs::recording
