// The Qt plugin: makes PupilTrackers for pupil://HOST:PORT. Optional query items (for tests and
// slow networks): timeout_ms (each Pupil Remote reply, default 1000), retry_s (between
// connection attempts, 1), data_timeout_s (no data this long: probe, 1), resync_s (10), and
// calibration_plugin (Pupil Capture's HMD calibration plugin, default HMD_Calibration).
#include <QObject>
#include <QRegularExpression>
#include <QUrlQuery>

#include "PupilTracker.h"
#include "plugins/EyeTracker.h"

namespace fivrs::eyetracking::pupil {

class PupilTrackerFactory : public QObject, public EyeTrackerFactory {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID FIVRS_EYE_TRACKER_FACTORY_IID FILE "pupil.json")
  Q_INTERFACES(fivrs::eyetracking::EyeTrackerFactory)

 public:
  QStringList schemes() const override { return {QStringLiteral("pupil")}; }

  std::unique_ptr<EyeTracker> create(const QUrl& url, QString* error) const override {
    const auto fail = [&](const QString& why) -> std::unique_ptr<EyeTracker> {
      if (error) *error = why;
      return nullptr;
    };
    if (url.scheme().toLower() != QLatin1String("pupil")) return fail(QStringLiteral("not a pupil:// URL"));
    if (!url.path().isEmpty() && url.path() != QLatin1String("/"))
      return fail(QStringLiteral("a pupil:// URL is pupil://HOST:PORT, without a path (got '%1')").arg(url.path()));
    PupilOptions o;
    if (!url.host().isEmpty()) o.host = url.host().toStdString();
    if (o.host.find(':') != std::string::npos) o.host = "[" + o.host + "]";  // IPv6 literal
    o.port = url.port(50020);
    if (o.port < 1 || o.port > 65535) return fail(QStringLiteral("port %1 is not 1..65535").arg(o.port));
    const QUrlQuery query(url);
    for (const auto& [key, value] : query.queryItems()) {
      if (key == QLatin1String("calibration_plugin")) {
        // A Python class name of Pupil Capture's: letters, digits and underscores.
        static const QRegularExpression name(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
        if (!name.match(value).hasMatch())
          return fail(QStringLiteral("calibration_plugin=%1 is not a plugin name (e.g. HMD_Calibration, HMD3DChoreographyPlugin)").arg(value));
        o.calibrationPlugin = value.toStdString();
        continue;
      }
      bool ok = false;
      const double v = value.toDouble(&ok);
      if (!ok || !(v > 0)) return fail(QStringLiteral("%1=%2 is not a positive number").arg(key, value));
      if (key == QLatin1String("timeout_ms")) o.requestTimeoutMs = int(v);
      else if (key == QLatin1String("retry_s")) o.retrySeconds = v;
      else if (key == QLatin1String("data_timeout_s")) o.dataTimeoutS = v;
      else if (key == QLatin1String("resync_s")) o.resyncSeconds = v;
      else
        return fail(QStringLiteral("unknown option '%1' (known: timeout_ms, retry_s, data_timeout_s, resync_s, calibration_plugin)").arg(key));
    }
    return std::make_unique<PupilTracker>(o);
  }
};

}  // namespace fivrs::eyetracking::pupil

#include "PupilPlugin.moc"
