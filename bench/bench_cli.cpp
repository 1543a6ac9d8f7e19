// fivrs-cli process start figures (issue #16), whole processes started from here:
//   cli_help_ms                        median wall time of `fivrs-cli --help`
//   cli_dicom_info_ratio_vs_dcm2niix   `fivrs-cli info dicom-mr-series --json` / `dcm2niix` converting
//                                      the same folder, alternating in one run
// Both are dominated by what the dynamic loader maps and relocates before main (app/cli/HeavyCommands.h).
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "Benchmark.h"

namespace fivrs::bench {
namespace {

constexpr int kRuns = 9;

// Wall time of one process run to its exit, in ms; nullopt (with *why) when it failed.
std::optional<double> timeProcess(const QString& exe, const QStringList& args, QString* why) {
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  QElapsedTimer t;
  t.start();
  p.start(exe, args);
  const bool finished = p.waitForFinished(60000);
  const double ms = t.nsecsElapsed() / 1e6;
  if (!finished || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    if (!finished) p.kill();
    *why = exe + " " + args.join(' ') + " failed: " + QString::fromLocal8Bit(p.readAll()).right(300);
    return std::nullopt;
  }
  return ms;
}

// The fivrs-cli beside this fivrs-bench, or $FIVRS_BENCH_CLI (to compare another build's).
QString cliPath() {
  const QString other = qEnvironmentVariable("FIVRS_BENCH_CLI");
  return other.isEmpty() ? QCoreApplication::applicationDirPath() + "/fivrs-cli" : other;
}

Figure cliHelp() {
  Figure f{std::nullopt, "ms", "lower", ""};
  const QString cli = cliPath();
  if (!QFileInfo(cli).isExecutable()) {
    f.note = "not measured: " + cli + " is missing (build the fivrs-cli target)";
    return f;
  }
  std::vector<double> ours, trivial;
  QString why;
  for (int n = 0; n <= kRuns; ++n) {  // run 0 warms the page cache, not counted
    const auto a = timeProcess(cli, {"--help"}, &why);
    const auto b = timeProcess("/bin/true", {}, &why);
    if (!a || !b) {
      f.note = "not measured: " + why;
      return f;
    }
    if (n > 0) ours.push_back(*a), trivial.push_back(*b);
  }
  f.value = median(ours);
  f.note = QString("median of %1 runs of 'fivrs-cli --help' (after one warm-up), whole process started from "
                   "fivrs-bench: %2 ms; for scale, /bin/true started the same way, alternating: %3 ms")
               .arg(kRuns).arg(*f.value, 0, 'f', 1).arg(median(trivial), 0, 'f', 1);
  return f;
}

Figure cliDicomInfoRatio() {
  Figure f{std::nullopt, "ratio", "lower", ""};
  const QString cli = cliPath();
  const QString dir = sharedData("dicom-mr-series");
  const QString dcm2niix = QStandardPaths::findExecutable("dcm2niix");
  if (!QFileInfo(cli).isExecutable()) f.note = "not measured: " + cli + " is missing (build the fivrs-cli target)";
  else if (dir.isEmpty()) f.note = "not measured: shared/data/dicom-mr-series is missing (set FIVRS_SHARED_DATA_DIR)";
  else if (dcm2niix.isEmpty()) f.note = "not measured: dcm2niix is not installed (apt-get install dcm2niix)";
  if (!f.note.isEmpty()) return f;
  std::vector<double> ours, peer;
  QString why;
  for (int n = 0; n <= kRuns; ++n) {  // alternating, so both see the same machine load; run 0 warms up
    const auto a = timeProcess(cli, {"info", dir, "--json"}, &why);
    QTemporaryDir out;  // a fresh folder each run: dcm2niix never renames around an old file
    const auto b = timeProcess(dcm2niix, {"-o", out.path(), "-f", "out", "-z", "n", dir}, &why);
    if (!a || !b) {
      f.note = "not measured: " + why;
      return f;
    }
    if (n > 0) ours.push_back(*a), peer.push_back(*b);
  }
  const double a = median(ours), b = median(peer);
  f.value = a / b;
  f.note = QString("median of %1 whole-process runs of 'fivrs-cli info dicom-mr-series --json' (load, sha256 of "
                   "the voxels, JSON): %2 ms, divided by the median of %1 runs, alternating with ours, of "
                   "'dcm2niix -o TMP -f out -z n dicom-mr-series' (the full conversion to NIfTI): %3 ms; "
                   "after one warm-up run of each")
               .arg(kRuns).arg(a, 0, 'f', 1).arg(b, 0, 'f', 1);
  return f;
}

const Register regHelp("cli_help_ms", cliHelp, Needs::Nothing);
const Register regInfo("cli_dicom_info_ratio_vs_dcm2niix", cliDicomInfoRatio, Needs::Nothing);

}  // namespace
}  // namespace fivrs::bench
