#pragma once
// Reads recordings written by SessionRecorder: one session = the batch files of one session_id,
// concatenated in file_index order. Files left by a killed recorder are opened in SWMR read
// mode and read up to their last flush (with a warning in Recording::warnings).
#include <string>
#include <vector>

#include "Recording.h"

namespace fivrs::recording {

// `path` is a folder (the one session in it, or the session `sessionId`) or one .h5 file (its
// session: all files with its session_id in the same folder). Throws std::runtime_error that names
// the file and what is wrong with it (not HDF5, not a FIVRS recording, schema too new, a dataset
// missing or of the wrong shape, several sessions in a folder and none chosen...).
Recording readRecording(const std::string& path, const std::string& sessionId = {});

// /metadata of one file (its file_index in *fileIndex when given); throws like readRecording.
RecordingMetadata readRecordingMetadata(const std::string& file, int* fileIndex = nullptr);

// Where the anatomy file named by meta.anatomy may be, for a replay that is not told: existing
// files of that name in `folders`, then in the recording's folder, its parent and the current
// folder, in that order. The caller must check meta.anatomySha256 before using one.
std::vector<std::string> anatomyCandidates(const Recording& recording, const std::vector<std::string>& folders = {});

// The session ids present in a folder, sorted.
std::vector<std::string> listSessions(const std::string& folder);

}  // namespace fivrs::recording
