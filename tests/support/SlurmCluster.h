#pragma once
// A real one-node Slurm cluster on this machine for the batch tests, as ../shared/STACK.md and
// the acceptance checks start it: munged (started once if its socket is missing), a temporary
// slurm.conf (root as SlurmUser and SlurmdUser, no accounting, the node "localhost" with this
// machine's cores in partition "debug"), slurmctld -D and slurmd -D as children of the test on
// ports picked free, and SLURM_CONF set in the test's environment so that sbatch, squeue and
// scontrol talk to it. Stopped (both daemons killed) when the object goes.
#include <unistd.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QThread>

#include <thread>

namespace fivrs::test {

class SlurmCluster {
 public:
  // Whether a cluster can be started here: Slurm and munge installed, and root (SlurmUser=root).
  static QString whyNot() {
    for (const char* program : {"slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "sinfo", "munged", "munge"})
      if (QStandardPaths::findExecutable(program).isEmpty() &&
          QStandardPaths::findExecutable(program, {"/usr/sbin", "/sbin"}).isEmpty())
        return QString("%1 is not installed (Debian slurm-wlm, munge)").arg(program);
    if (::geteuid() != 0) return "the one-node cluster runs its daemons as root";
    return {};
  }

  ~SlurmCluster() {
    for (QProcess* p : {&slurmd_, &slurmctld_}) {
      if (p->state() == QProcess::NotRunning) continue;
      p->terminate();
      if (!p->waitForFinished(5000)) p->kill(), p->waitForFinished(2000);
    }
  }

  // Starts the daemons and waits (up to 30 s) for the node to be idle. False with *error.
  bool start(QString* error) {
    if (!dir_.isValid()) return fail(error, "no temporary folder");
    // A socket file is no proof: a machine restored from a snapshot keeps /run/munge/munge.socket.2
    // with no munged behind it, and then every Slurm command retries munge until it times out.
    if (!mungeAnswers()) {
      QDir().mkpath("/run/munge");
      QDir().mkpath("/var/log/munge");
      QDir().mkpath("/var/lib/munge");
      QProcess::execute("chown", {"munge:munge", "/run/munge", "/var/log/munge", "/var/lib/munge"});
      // --force: take over a stale socket and lock. A system daemon: it stays for later tests.
      QProcess::execute("munged", {"--force"});
      if (!mungeAnswers()) return fail(error, "munged does not answer (munge -n fails); see /var/log/munge/munged.log");
    }
    QDir(dir_.path()).mkpath("state");
    QDir(dir_.path()).mkpath("spool");
    const QString d = dir_.path();
    conf_ = dir_.filePath("slurm.conf");
    QFile f(conf_);
    if (!f.open(QIODevice::WriteOnly)) return fail(error, "cannot write " + conf_);
    f.write(QString("ClusterName=fivrstest\nSlurmctldHost=localhost\nSlurmUser=root\nSlurmdUser=root\n"
                    "AuthType=auth/munge\nStateSaveLocation=%1/state\nSlurmdSpoolDir=%1/spool\n"
                    "SlurmctldPidFile=%1/slurmctld.pid\nSlurmdPidFile=%1/slurmd.pid\n"
                    "SlurmctldPort=%2\nSlurmdPort=%3\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                    "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nReturnToService=2\n"
                    "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
                    "NodeName=localhost CPUs=%4 State=UNKNOWN\n"
                    "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n")
                .arg(d)
                .arg(freePort())
                .arg(freePort())
                .arg(std::max(1u, std::thread::hardware_concurrency()))
                .toUtf8());
    f.close();
    qputenv("SLURM_CONF", conf_.toUtf8());
    for (auto [p, name] : {std::pair{&slurmctld_, "slurmctld"}, std::pair{&slurmd_, "slurmd"}}) {
      p->setProcessChannelMode(QProcess::MergedChannels);
      p->setStandardOutputFile(dir_.filePath(QString(name) + ".log"));
      p->start(name, {"-D"});
      if (!p->waitForStarted(5000)) return fail(error, QString("cannot start ") + name);
    }
    // Up to 40 s in all, so that a cluster that never comes up is reported well inside the test's
    // own time limit, with what the daemons said.
    QElapsedTimer waited;
    waited.start();
    while (waited.elapsed() < 40000) {
      if (slurmctld_.state() == QProcess::NotRunning || slurmd_.state() == QProcess::NotRunning) break;
      QProcess sinfo;
      sinfo.start("sinfo", {"-h", "-o", "%T"});
      if (!sinfo.waitForFinished(5000)) sinfo.kill(), sinfo.waitForFinished(1000);
      if (sinfo.readAllStandardOutput().contains("idle")) return true;
      QThread::msleep(500);
    }
    return fail(error, "the one-node Slurm did not come up.\nslurmctld.log:\n" + tail("slurmctld.log") +
                           "\nslurmd.log:\n" + tail("slurmd.log"));
  }

  QString conf() const { return conf_; }

 private:
  static bool mungeAnswers() {
    QProcess munge;
    munge.start("munge", {"-n"});
    munge.closeWriteChannel();
    if (!munge.waitForFinished(5000)) {
      munge.kill();
      munge.waitForFinished(1000);
      return false;
    }
    return munge.exitStatus() == QProcess::NormalExit && munge.exitCode() == 0;
  }
  QString tail(const QString& log) const {
    QFile f(dir_.filePath(log));
    if (!f.open(QIODevice::ReadOnly)) return "(none)";
    const QByteArray all = f.readAll();
    return QString::fromUtf8(all.right(2000));
  }
  static int freePort() {
    QTcpServer s;
    s.listen(QHostAddress::LocalHost, 0);
    return s.serverPort();
  }
  static bool fail(QString* error, const QString& why) {
    if (error) *error = why;
    return false;
  }

  QTemporaryDir dir_;
  QString conf_;
  QProcess slurmctld_, slurmd_;
};

}  // namespace fivrs::test
