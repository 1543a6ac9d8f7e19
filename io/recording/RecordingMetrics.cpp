#include "RecordingMetrics.h"

namespace fivrs::recording {

sim::MetricsInput metricsInput(const Recording& rec) {
  sim::MetricsInput in;
  for (const PoseSample& p : rec.drillPoses) {
    in.poseTime.push_back(p.time);
    in.drillPosition.push_back(p.pose.position);
    in.drillAxis.push_back(p.pose.axis());
  }
  for (const WrenchSample& w : rec.wrenches) {
    in.forceTime.push_back(w.time);
    in.force.push_back(w.force);
  }
  for (const sim::VoxelRemoval& r : rec.removals) {
    in.removalTime.push_back(r.time);
    in.removalSegment.push_back(r.segmentIndex);
  }
  for (const sim::VoxelRestoration& r : rec.restorations) {
    in.restorationTime.push_back(r.time);
    in.restorationSegment.push_back(rec.meta.findSegment(r.layer, r.label));
  }
  for (const BurrSample& b : rec.burrChanges) in.burrChanges.push_back({b.time, b.burr});
  for (const SegmentInfo& s : rec.meta.segments) {
    in.segmentNames.push_back(s.name);
    in.segmentCritical.push_back(s.critical);
  }
  in.voxelVolumeMm3 = rec.meta.geometry.voxelVolumeMm3();
  for (const RecordedEvent& e : rec.events) in.warnings += e.kind == "warning_enter";
  // No segmentation camera is recorded yet, so nothing says which segment gaze fell on.
  in.gaze = rec.gaze;
  in.pupil = rec.pupil;
  return in;
}

}  // namespace fivrs::recording
