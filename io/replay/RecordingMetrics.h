#pragma once
// A recording as the skill metrics see it (sim/metrics/SessionMetrics.h): `fivrs-cli metrics` and the
// Metrics dock both build their input here, so both report the same numbers.
#include "io/recording/Recording.h"
#include "sim/metrics/SessionMetrics.h"

namespace fivrs::recording {

sim::MetricsInput metricsInput(const Recording& recording);

}  // namespace fivrs::recording
