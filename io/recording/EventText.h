#pragma once
// The events/value text of a simulation event: the segment's NAME for warnings and violations
// (resolved through the recording's segment table, so the file needs nothing else to be read),
// the burr for burr changes, the voxel count for undo/reset.
#include <string>

#include "RecordingMetadata.h"
#include "sim/streams/SimulationOutput.h"

namespace fivrs::recording {

std::string eventValueText(const sim::SimEvent& event, const RecordingMetadata& meta);

}  // namespace fivrs::recording
