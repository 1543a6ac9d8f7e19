#include "ScalarMetrics.h"

namespace fivrs::sim {

std::vector<ScalarMetric> scalarMetrics(const SessionMetrics& m) {
  return {
      {"Procedure time", "s", m.procedureTimeS, 1},
      {"Drilling time", "s", m.drillingTimeS, 1},
      {"Path length", "mm", m.pathLengthMm, 1},
      {"Mean velocity", "mm/s", m.meanVelocityMmS, 2},
      {"Mean acceleration", "mm/s\u00b2", m.meanAccelerationMmS2, 1},
      {"Mean jerk", "mm/s\u00b3", m.meanJerkMmS3, 0},
      {"Strokes", "", double(m.strokeCount()), 0},
      {"Mean force", "N", m.meanForceN, 2},
      {"Max force", "N", m.maxForceN, 2},
      {"Removed", "mm\u00b3", m.removedVolumeMm3, 1},
      {"Critical violations (voxels)", "", double(m.criticalViolations), 0},
      {"Warnings", "", double(m.warnings), 0},
  };
}

}  // namespace fivrs::sim
