#pragma once
// /metadata of one batch file: the attributes INTERFACES.md lists and the segment table as a
// compound dataset (label_value int32, layer int32, name string, colour float64[3],
// critical uint8), which h5py reads as a structured array.
#include <H5Cpp.h>

#include <string>

#include "RecordingMetadata.h"

namespace fivrs::recording {

struct FileMetadata {
  RecordingMetadata meta;  // meta.schemaVersion and meta.createdUtc are this file's
  int fileIndex = 0;
};

void writeMetadata(H5::H5File& file, const RecordingMetadata& meta, int fileIndex, const std::string& createdUtc);

// Throws std::runtime_error saying what is missing or wrong (without the file name: the caller
// adds it). A schema_version newer than this build's is refused.
FileMetadata readMetadata(const H5::H5File& file);

// "2024-05-01T12:00:00Z"
std::string currentUtc();

}  // namespace fivrs::recording
