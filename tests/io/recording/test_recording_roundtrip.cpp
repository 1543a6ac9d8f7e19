// What goes into the recorder comes out of the reader, across batch files, bit for bit.
#include <QFile>
#include <QTemporaryDir>

#include <H5Cpp.h>

#include "RecordingTest.h"
#include "RecordingTestUtil.h"
#include "io/recording/Hdf5Util.h"
#include "io/recording/MetadataIo.h"
#include "io/recording/RecordingFileReader.h"
#include "io/recording/RecordingSchema.h"
#include "io/recording/SessionReader.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;
using namespace fivrs::rectest;
using fivrs::recording::Recording;

void TestRecording::threeBatchFilesRoundTrip() {
  QTemporaryDir dir;
  SyntheticOptions so;
  so.seconds = 75.0;
  const SyntheticSession s = SyntheticSession::make(so);
  recording::RecorderOptions ro;
  ro.folder = dir.path().toStdString() + "/rec";
  ro.sessionId = "trial 1";  // sanitised to trial-1
  ro.batchSeconds = 30.0;
  const RecordResult r = recordSession(s, ro);
  QVERIFY(r.started);
  QVERIFY(r.pushed);
  QVERIFY2(r.error.empty(), r.error.c_str());
  QCOMPARE(r.sessionId, std::string("trial-1"));
  QCOMPARE(h5Files(QString::fromStdString(ro.folder)),
           QStringList({"trial-1_0000.h5", "trial-1_0001.h5", "trial-1_0002.h5"}));
  QCOMPARE(r.stats.states, uint64_t(s.states.size()));
  QCOMPARE(r.stats.removals, uint64_t(s.removals.size()));
  QCOMPARE(r.stats.dropped, uint64_t(0));

  const Recording rec = recording::readRecording(ro.folder);
  QCOMPARE(rec.files.size(), std::size_t(3));
  QVERIFY2(rec.warnings.empty(), rec.warnings.empty() ? "" : rec.warnings.front().c_str());
  QCOMPARE(rec.meta.sessionId, std::string("trial-1"));
  QCOMPARE(rec.meta.schemaVersion, recording::kSchemaVersion);
  QCOMPARE(rec.meta.batchSeconds, 30.0);

  // Removals: every field, event_index 0..N-1 across the three files.
  QCOMPARE(rec.removals.size(), s.removals.size());
  for (std::size_t n = 0; n < s.removals.size(); ++n) {
    const sim::VoxelRemoval &a = s.removals[n], &b = rec.removals[n];
    QCOMPARE(b.eventIndex, uint64_t(n));
    if (a.time != b.time || a.i != b.i || a.j != b.j || a.k != b.k || a.label != b.label || a.layer != b.layer ||
        a.segmentIndex != b.segmentIndex)
      QFAIL(qPrintable(QString("removal %1 differs").arg(n)));
  }
  QCOMPARE(rec.restorations.size(), s.restorations.size());
  for (std::size_t n = 0; n < s.restorations.size(); ++n) {
    const sim::VoxelRestoration &a = s.restorations[n], &b = rec.restorations[n];
    QVERIFY(a.time == b.time && a.i == b.i && a.j == b.j && a.k == b.k && a.label == b.label &&
            a.removalsBefore == b.removalsBefore);
  }
  // States: poses and wrench at every tick.
  const std::vector<recording::RecordedState> states = rec.states();
  QCOMPARE(states.size(), s.states.size());
  for (std::size_t n = 0; n < s.states.size(); ++n) {
    const sim::DrillState& a = s.states[n];
    const recording::RecordedState& b = states[n];
    if (a.time != b.time || !(a.goal == b.goal) || !(a.burr == b.burr) || a.force != b.force || a.torque != b.torque)
      QFAIL(qPrintable(QString("state %1 differs").arg(n)));
  }
  // Events, with the segment's name for warnings.
  QCOMPARE(rec.events.size(), s.events.size());
  for (std::size_t n = 0; n < s.events.size(); ++n) {
    QCOMPARE(rec.events[n].time, s.events[n].time);
    QCOMPARE(rec.events[n].kind, std::string(sim::simEventKindName(s.events[n].kind)));
    QCOMPARE(rec.events[n].number, s.events[n].value);
  }
  bool sawWarning = false;
  for (const recording::RecordedEvent& e : rec.events)
    if (e.kind == "warning_enter") {
      QCOMPARE(e.value, std::string("Facial nerve"));
      sawWarning = true;
    }
  QVERIFY(sawWarning);
  // Burr: the first one, the one each later file starts with, and the change at 40 s.
  QCOMPARE(rec.burrChanges.size(), std::size_t(4));
  const double times[4] = {0.0, 30.0, 40.0, 60.0};
  const double sizes[4] = {4.0, 4.0, 2.0, 2.0};
  for (int n = 0; n < 4; ++n) {
    QCOMPARE(rec.burrChanges[n].time, times[n]);
    QCOMPARE(rec.burrChanges[n].burr.diameterMm, sizes[n]);
  }
  QVERIFY(rec.burrChanges[2].burr.type == sim::BurrType::Diamond);

  // A replay that is not told where the anatomy is looks beside the recording folder.
  {
    QFile anatomy(dir.path() + "/block.seg.nrrd");
    QVERIFY(anatomy.open(QIODevice::WriteOnly));
  }
  const std::vector<std::string> candidates = recording::anatomyCandidates(rec);
  QCOMPARE(candidates.size(), std::size_t(1));
  QCOMPARE(QString::fromStdString(candidates[0]), QDir(dir.path()).absoluteFilePath("block.seg.nrrd"));

  // Each file holds its own stretch of time: the batch boundary is clean across groups.
  for (int f = 0; f < 3; ++f) {
    const Recording one = recording::readRecording(rec.files[f]);
    QCOMPARE(one.files.size(), std::size_t(3));  // a file path reads its whole session
  }
  {
    recording::QuietHdf5Errors quiet;
    bool interrupted = true;
    H5::H5File f = recording::openRecordingFile(rec.files[1], &interrupted);
    QVERIFY(!interrupted);
    Recording part;
    recording::readFileRows(f, rec.files[1], rec.meta, part);
    QVERIFY(!part.drillPoses.empty() && !part.removals.empty());
    QCOMPARE(part.drillPoses.front().time, 30.0);
    QVERIFY(part.drillPoses.back().time < 60.0);
    QVERIFY(part.removals.front().time >= 30.0 && part.removals.back().time < 60.0);
  }
}

void TestRecording::metadataFromDataset() {
  auto d = test::makeBoxesDataset();
  d->format = "nrrd";
  d->sourcePath = "/data/DOE^JOHN/ct_head.seg.nrrd";
  const std::string sha(64, 'b');
  const recording::RecordingMetadata m = recording::RecordingMetadata::fromDataset(*d, sha, "P-003");
  QCOMPARE(m.anatomy, std::string("ct_head.seg.nrrd"));  // the file name only, never the folders
  QCOMPARE(m.participant, std::string("P-003"));
  QCOMPARE(m.geometry.dims, d->geometry().dims);
  QCOMPARE(m.segments.size(), std::size_t(2));
  QCOMPARE(m.segments[1].name, std::string("Facial nerve"));
  QVERIFY(m.segments[1].critical);
  QCOMPARE(m.findSegment(0, 2), 1);
  QCOMPARE(m.segmentName(1), std::string("Facial nerve"));
  QCOMPARE(m.segmentName(-1), std::string());
  d->format = "dicom";
  d->sourcePath = "/data/DOE^JOHN";
  QCOMPARE(recording::RecordingMetadata::anatomyName(*d, sha), std::string("dicom-series-bbbbbbbbbbbb"));
  d->format = "demo";
  d->id = "demo:temporal-bone";
  QCOMPARE(recording::RecordingMetadata::anatomyName(*d, sha), std::string("demo:temporal-bone"));
}

void TestRecording::metadataAttributes() {
  QTemporaryDir dir;
  SyntheticOptions so;
  so.seconds = 1.0;
  recording::RecorderOptions ro;
  ro.folder = dir.path().toStdString();
  ro.sessionId = "meta";
  recording::RecordingMetadata meta = SyntheticSession::metadata();
  meta.geometry.direction = {0, 1, 0, -1, 0, 0, 0, 0, 1};
  meta.segments[0].name = "Os temporale \xc3\xa9";  // UTF-8 survives
  const RecordResult r = recordSession(SyntheticSession::make(so), ro, meta);
  QCOMPARE(r.files.size(), std::size_t(1));
  const recording::RecordingMetadata back = recording::readRecordingMetadata(r.files[0]);
  QCOMPARE(back.participant, meta.participant);
  QCOMPARE(back.anatomy, meta.anatomy);
  QCOMPARE(back.anatomySha256, meta.anatomySha256);
  QCOMPARE(back.geometry.dims, meta.geometry.dims);
  QCOMPARE(back.geometry.spacing, meta.geometry.spacing);
  QCOMPARE(back.geometry.origin, meta.geometry.origin);
  QCOMPARE(back.geometry.direction, meta.geometry.direction);
  QCOMPARE(back.segments.size(), meta.segments.size());
  for (std::size_t n = 0; n < meta.segments.size(); ++n) QVERIFY(back.segments[n] == meta.segments[n]);
  QCOMPARE(back.softwareVersion, recording::RecordingMetadata::defaultSoftwareVersion());
  QVERIFY(!back.createdUtc.empty() && back.createdUtc.back() == 'Z');
}

// Another process may read the file the recorder is writing (SWMR) and sees what was flushed.
void TestRecording::liveFileIsReadable() {
  QTemporaryDir dir;
  const QString folder = dir.path() + "/live";
  QProcess child;
  startRecordingChild(child, folder, 3.0, 30.0);
  // Read while it writes, once more than 0.8 s of it has been committed (every 0.2 s).
  Recording live;
  QTRY_VERIFY_WITH_TIMEOUT((live = recording::readRecording(folder.toStdString())).endTime() > 0.8, 20000);
  QVERIFY(child.waitForFinished(20000));
  QCOMPARE(child.exitCode(), 0);
  QVERIFY(!live.warnings.empty());  // "was not closed": it was still being written
  const Recording done = recording::readRecording(folder.toStdString());
  QVERIFY(done.warnings.empty());
  QCOMPARE(done.drillPoses.size(), std::size_t(3000));
}
