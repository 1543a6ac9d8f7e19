#include "RecordingMetrics.h"

#include "GazeSegmentation.h"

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
  in.gaze = rec.gaze;
  in.pupil = rec.pupil;
  if (!rec.gaze.empty()) {
    // Every sample's segment now (the frames are read once, lazily, from the files), so the
    // function the metrics get owns its data and outlives the files being open: the Metrics dock
    // keeps the input and computes again later.
    GazeSegments segments = segmentGaze(rec.files, rec.meta.segments, rec.gaze);
    if (segments.frames > 0) in.gazeSegment = sim::sampleSegmentFunction(rec.gaze, segments.segment);
    in.gazeNotes = std::move(segments.notes);
  }
  return in;
}

}  // namespace fivrs::recording
