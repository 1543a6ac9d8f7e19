// Entry point of test_recording and its child modes (RecordingTest.h).
#include <sys/resource.h>

#include <QCoreApplication>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <thread>

#include "RecordingTest.h"
#include "SyntheticSession.h"
#include "io/recording/SessionRecorder.h"

namespace fivrs::rectest {

namespace {
std::string gSelf;

sim::ChannelOptions recorderChannel() {
  sim::ChannelOptions o;
  o.occupancy = false;
  return o;
}

// Records SECONDS of the synthetic session in real time; "started" on stdout once the first
// file exists, so the parent knows when simulation time 0 was.
int childRealtime(const std::string& folder, double seconds, double batch, bool swmr) {
  SyntheticOptions so;
  so.seconds = seconds;
  const SyntheticSession s = SyntheticSession::make(so);
  sim::SimulationChannel channel(recorderChannel());
  recording::RecorderOptions ro;
  ro.folder = folder;
  ro.sessionId = "killed";
  ro.batchSeconds = batch;
  ro.swmr = swmr;
  recording::SessionRecorder recorder(ro, SyntheticSession::metadata(), channel);
  if (!recorder.start()) return 3;
  std::printf("started\n");
  std::fflush(stdout);
  s.push(channel, true);
  recorder.stop();
  return 0;
}

// The per-file size limit makes write() fail with EFBIG exactly as a full disk fails with
// ENOSPC, without root and without a real small file system. Batches of 2 s: the first two are
// small, the third gets a burst of 600k removals that cannot fit, the fourth is small again.
int childDiskFull(const std::string& folder, long limitBytes) {
  std::signal(SIGXFSZ, SIG_IGN);  // else the kernel kills the process at the limit
  rlimit limit{static_cast<rlim_t>(limitBytes), static_cast<rlim_t>(limitBytes)};
  if (setrlimit(RLIMIT_FSIZE, &limit) != 0) return 4;
  SyntheticOptions so;
  so.seconds = 8.0;
  so.rateHz = 200.0;
  so.burstSize = 20;
  so.undoAt = 1.0;
  SyntheticSession s = SyntheticSession::make(so);
  // The burst: tick at 5.0 s gets 600k extra removals (event indices shifted after it).
  const std::size_t tick = 1000, at = s.removalStart[tick];
  std::vector<sim::VoxelRemoval> burst;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int32_t> anywhere(0, 299);  // random: deflate cannot shrink it below the limit
  for (int b = 0; b < 600000; ++b) {
    sim::VoxelRemoval r;
    r.time = s.states[tick].time;
    r.i = anywhere(rng);
    r.j = anywhere(rng);
    r.k = anywhere(rng);
    r.label = 1;
    r.segmentIndex = 0;
    burst.push_back(r);
  }
  s.removals.insert(s.removals.begin() + static_cast<std::ptrdiff_t>(at), burst.begin(), burst.end());
  for (std::size_t q = tick + 1; q < s.removalStart.size(); ++q) s.removalStart[q] += burst.size();
  for (std::size_t q = 0; q < s.removals.size(); ++q) s.removals[q].eventIndex = q;

  sim::SimulationChannel channel(recorderChannel());
  recording::RecorderOptions ro;
  ro.folder = folder;
  ro.sessionId = "full";
  ro.batchSeconds = 2.0;
  // Scaled down with the limit: a 512 kB reserve (the default chunks are small enough that one
  // commit, new rows plus the partly filled chunks it rewrites, stays well inside it).
  ro.reserveBytes = 512u << 10;
  int callbacks = 0;
  ro.onError = [&](const std::string&) { ++callbacks; };
  recording::SessionRecorder recorder(ro, SyntheticSession::metadata(), channel);
  recorder.start();
  const bool drained = s.push(channel, false, 10.0);
  recorder.stop();
  const recording::RecorderStats st = recorder.stats();
  std::ofstream report(folder + "/report.txt");
  report << "drained " << (drained ? 1 : 0) << "\ncallbacks " << callbacks << "\nerrors " << st.errors << "\ndropped "
         << st.dropped << "\nfiles " << recorder.files().size() << "\nerror " << recorder.lastError() << "\n";
  return 0;
}

int writeSample(const std::string& folder) {
  SyntheticOptions so;
  so.seconds = 7.0;
  so.burrChangeAt = 4.0;
  so.undoAt = 2.0;
  const SyntheticSession s = SyntheticSession::make(so);
  sim::SimulationChannel channel(recorderChannel());
  recording::RecorderOptions ro;
  ro.folder = folder;
  ro.sessionId = "sample";
  ro.batchSeconds = 3.0;
  recording::SessionRecorder recorder(ro, SyntheticSession::metadata(), channel);
  if (!recorder.start()) return 3;
  const bool ok = s.push(channel, false);
  recorder.stop();
  for (const std::string& f : recorder.files()) std::printf("%s\n", f.c_str());
  return ok && recorder.ok() ? 0 : 5;
}
}  // namespace

std::string selfPath() { return gSelf; }

int childMain(int argc, char** argv) {
  const std::string mode = argv[1];
  if (mode == "--child-realtime" && argc >= 5)
    return childRealtime(argv[2], std::atof(argv[3]), std::atof(argv[4]), !(argc >= 6 && std::strcmp(argv[5], "flush") == 0));
  if (mode == "--child-diskfull" && argc >= 4) return childDiskFull(argv[2], std::atol(argv[3]));
  if (mode == "--write-sample" && argc >= 3) return writeSample(argv[2]);
  std::fprintf(stderr, "unknown child mode %s\n", mode.c_str());
  return 2;
}

}  // namespace fivrs::rectest

int main(int argc, char** argv) {
  fivrs::rectest::gSelf = argv[0];
  if (argc > 1 && (std::strncmp(argv[1], "--child", 7) == 0 || std::strcmp(argv[1], "--write-sample") == 0))
    return fivrs::rectest::childMain(argc, argv);
  QCoreApplication app(argc, argv);
  fivrs::rectest::gSelf = QCoreApplication::applicationFilePath().toStdString();
  TestRecording test;
  return QTest::qExec(&test, argc, argv);
}
