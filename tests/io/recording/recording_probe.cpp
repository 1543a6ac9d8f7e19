// Measurements behind io/recording's choices (not a test; results in io/recording/README.md):
//   recording_probe compression [SECONDS]
//       writes SECONDS (default 30) of a synthetic 1 kHz session (6000 removals/s) with each
//       chunk/deflate/shuffle layout, committing every 0.2 s like the recorder, and prints the
//       writer's time per simulated second and the bytes per simulated second
//   recording_probe kill swmr|flush N [REMOVALS_PER_BURST]
//       N times: records in real time in a child (a burst every 50 ms, 300 removals by default),
//       SIGKILLs it at a random moment in 0.5..6 s, then opens every file with the C++ reader and
//       h5py and checks how much survived; prints a tally
//   recording_probe child swmr|flush FOLDER BURST   (the child of `kill`)
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QDir>
#include <QTemporaryDir>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "io/recording/Hdf5Util.h"
#include "io/recording/RecordingFile.h"
#include "io/recording/RecordingFileReader.h"
#include "io/recording/SessionReader.h"
#include "io/recording/SessionRecorder.h"
#include "SyntheticSession.h"

using namespace fivrs;
using Clock = std::chrono::steady_clock;

namespace {

struct Result {
  double writeMsPerSecond = 0, bytesPerSecond = 0;
};

Result writeOnce(const rectest::SyntheticSession& s, const recording::StorageLayout& layout, const std::string& path,
                 double seconds) {
  recording::FileOptions fo;
  fo.storage = layout;
  const auto t0 = Clock::now();
  {
    recording::RecordingFile f(path, rectest::SyntheticSession::metadata(), 0, fo);
    for (std::size_t n = 0; n < s.states.size(); ++n) {
      for (std::size_t q = s.removalStart[n]; q < s.removalStart[n + 1]; ++q) f.add(s.removals[q]);
      for (std::size_t q = s.restorationStart[n]; q < s.restorationStart[n + 1]; ++q) f.add(s.restorations[q]);
      for (std::size_t q = s.eventStart[n]; q < s.eventStart[n + 1]; ++q)
        f.addEvent(s.events[q].time, sim::simEventKindName(s.events[q].kind), "", s.events[q].value);
      f.add(s.states[n]);
      if (n % 200 == 199) f.commit();  // every 0.2 s, as the recorder commits
    }
    f.close();
  }
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  struct stat st {};
  ::stat(path.c_str(), &st);
  return {ms / seconds, static_cast<double>(st.st_size) / seconds};
}

int compression(double seconds) {
  rectest::SyntheticOptions so;
  so.seconds = seconds;
  const rectest::SyntheticSession s = rectest::SyntheticSession::make(so);
  QTemporaryDir dir;
  recording::QuietHdf5Errors quiet;
  // Bytes the rows hold: per state two poses (time + 7) and a wrench (time + 6), per removal
  // ijk, label, layer, time, event_index.
  const double rawPerSecond =
      (static_cast<double>(s.states.size()) * (8 * (8 + 8 + 7)) + static_cast<double>(s.removals.size()) * 36) / seconds;
  std::printf("synthetic: %.0f states/s, %.0f removals/s, raw %.0f kB/s; commit every 0.2 s\n", s.states.size() / seconds,
              s.removals.size() / seconds, rawPerSecond / 1000);
  std::printf("%-34s %12s %12s %8s\n", "layout (pose/voxel chunk rows)", "write ms/s", "kB/s", "ratio");
  struct Config {
    int level;
    bool shuffle;
    std::size_t continuous, voxels;
  };
  std::vector<Config> configs;
  const std::vector<std::pair<std::size_t, std::size_t>> chunkSizes = {
      {32, 256}, {64, 512}, {128, 1024}, {256, 2048}, {512, 4096}, {1024, 8192}, {4096, 32768}, {128, 4096}, {512, 1024}};
  for (int level : {0, 1, 4, 6, 9})
    for (bool shuffle : {false, true})
      for (const auto& chunks : chunkSizes) {
        if (level == 0 && shuffle) continue;
        // Without shuffle only level 1 (the trend is the same); level 9 only at one chunk size.
        if (!shuffle && level > 1) continue;
        if (level == 9 && chunks.first != 128) continue;
        configs.push_back({level, shuffle, chunks.first, chunks.second});
      }
  int n = 0;
  for (const Config& c : configs) {
    recording::StorageLayout l;
    l.continuous = {c.continuous, c.level, c.shuffle};
    l.voxels = {c.voxels, c.level, c.shuffle};
    l.sparse = {64, c.level, c.shuffle};
    Result best{1e9, 0};
    for (int rep = 0; rep < 3; ++rep) {  // best of 3: the machine is shared
      const std::string path = dir.filePath(QString("p%1.h5").arg(n++)).toStdString();
      const Result r = writeOnce(s, l, path, seconds);
      if (r.writeMsPerSecond < best.writeMsPerSecond) best = r;
    }
    char name[64];
    std::snprintf(name, sizeof name, "%s %zu/%zu", c.level == 0 ? "none" : (std::string("gzip ") + std::to_string(c.level) + (c.shuffle ? "+shuffle" : "")).c_str(),
                  c.continuous, c.voxels);
    std::printf("%-34s %12.2f %12.1f %8.2f\n", name, best.writeMsPerSecond, best.bytesPerSecond / 1000,
                rawPerSecond / best.bytesPerSecond);
    std::fflush(stdout);
  }
  return 0;
}

int child(bool swmr, const std::string& folder, int burst) {
  rectest::SyntheticOptions so;
  so.seconds = 10.0;
  so.burstSize = burst;
  const rectest::SyntheticSession s = rectest::SyntheticSession::make(so);
  sim::ChannelOptions co;
  co.occupancy = false;
  sim::SimulationChannel channel(co);
  recording::RecorderOptions ro;
  ro.folder = folder;
  ro.sessionId = "k";
  ro.batchSeconds = 2.0;
  ro.swmr = swmr;
  recording::SessionRecorder recorder(ro, rectest::SyntheticSession::metadata(), channel);
  recorder.start();
  std::printf("started\n");
  std::fflush(stdout);
  s.push(channel, true);
  recorder.stop();
  return 0;
}

int kill(const char* self, bool swmr, int times, const char* burst) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> when(0.5, 6.0);
  int unreadable = 0, lostMoreThanOne = 0;
  double worstLoss = 0;
  for (int n = 0; n < times; ++n) {
    QTemporaryDir dir;
    const std::string folder = dir.path().toStdString();
    int out[2];
    if (pipe(out) != 0) return 1;
    const pid_t pid = fork();
    if (pid == 0) {
      dup2(out[1], 1);
      execl(self, self, "child", swmr ? "swmr" : "flush", folder.c_str(), burst, static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    char line[16] = {};
    if (read(out[0], line, sizeof line - 1) <= 0) return 1;
    const auto zero = Clock::now();
    const double at = when(rng);
    std::this_thread::sleep_until(zero + std::chrono::duration<double>(at));
    ::kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    close(out[0]);
    double end = 0;
    bool ok = true;
    std::string why;
    try {
      end = recording::readRecording(folder).endTime();
    } catch (const std::exception& e) {
      ok = false;
      why = e.what();
    }
    const std::string py = "/usr/bin/python3 -c \"import glob,h5py,sys\nfor f in glob.glob('" + folder +
                           "/*.h5'):\n  try: h5py.File(f,'r').close()\n  except Exception: h5py.File(f,'r',swmr=True).close()\" 2>/dev/null";
    const bool h5pyOk = std::system(py.c_str()) == 0;
    if (!ok || !h5pyOk) ++unreadable;
    const double loss = at - end;
    if (ok && loss > 1.0) ++lostMoreThanOne;
    if (ok && loss > worstLoss) worstLoss = loss;
    std::printf("kill at %.2f s: %s, h5py %s, recording ends at %.2f s %s\n", at, ok ? "reader ok" : "READER FAILS",
                h5pyOk ? "ok" : "FAILS", end, why.c_str());
    std::fflush(stdout);
  }
  std::printf("%s: %d kills, %d with a file that does not open, %d lost more than 1 s, worst loss %.2f s\n",
              swmr ? "swmr" : "flush", times, unreadable, lostMoreThanOne, worstLoss);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "compression") return compression(argc > 2 ? std::atof(argv[2]) : 30.0);
  if (mode == "child" && argc > 4) return child(std::strcmp(argv[2], "swmr") == 0, argv[3], std::atoi(argv[4]));
  if (mode == "kill" && argc > 3)
    return kill(argv[0], std::strcmp(argv[2], "swmr") == 0, std::atoi(argv[3]), argc > 4 ? argv[4] : "300");
  std::fprintf(stderr, "usage: recording_probe compression [SECONDS] | kill swmr|flush N [REMOVALS_PER_BURST]\n");
  return 2;
}
