#include "EyeTrackerLoader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QPluginLoader>

namespace fivrs::eyetracking {

namespace {

QString executableFolder() {
  if (QCoreApplication::instance()) return QCoreApplication::applicationDirPath();
  // Before a QCoreApplication exists (a library test): the kernel knows the executable.
  return QFileInfo(QFile::symLinkTarget(QStringLiteral("/proc/self/exe"))).absolutePath();
}

bool isLibraryName(const QString& name) {
  return name.endsWith(QLatin1String(".so")) || name.contains(QLatin1String(".so."));
}

}  // namespace

QString applicationPluginFolder() {
  return QDir::cleanPath(executableFolder() + QStringLiteral("/../plugins"));
}

std::vector<EyeTrackerPluginInfo> listEyeTrackerPlugins(const QString& folder) {
  std::vector<EyeTrackerPluginInfo> out;
  const QDir dir(folder);
  for (const QFileInfo& file : dir.entryInfoList(QDir::Files, QDir::Name)) {
    if (!isLibraryName(file.fileName())) continue;
    EyeTrackerPluginInfo info;
    info.file = file.absoluteFilePath();
    // Reads the plugin's metadata from the file without running any of its code.
    QPluginLoader loader(info.file);
    const QJsonObject meta = loader.metaData();
    if (meta.isEmpty()) {
      info.problem = QStringLiteral("not a Qt plugin (%1)").arg(loader.errorString());
    } else if (meta.value(QLatin1String("IID")).toString() != QLatin1String(FIVRS_EYE_TRACKER_FACTORY_IID)) {
      info.problem = QStringLiteral("a plugin of another kind (%1)").arg(meta.value(QLatin1String("IID")).toString());
    } else {
      for (const QJsonValue& s : meta.value(QLatin1String("MetaData")).toObject().value(QLatin1String("schemes")).toArray())
        info.schemes.append(s.toString().toLower());
      if (info.schemes.isEmpty()) info.problem = QStringLiteral("its metadata names no URL schemes");
    }
    out.push_back(info);
  }
  return out;
}

std::unique_ptr<EyeTracker> createEyeTracker(const QString& url, QString* error) {
  return createEyeTracker(url, applicationPluginFolder(), error);
}

std::unique_ptr<EyeTracker> createEyeTracker(const QString& text, const QString& folder, QString* error) {
  const auto fail = [&](const QString& message) -> std::unique_ptr<EyeTracker> {
    if (error) *error = message;
    return nullptr;
  };
  const QUrl url(text, QUrl::StrictMode);
  if (!url.isValid() || url.scheme().isEmpty())
    return fail(QStringLiteral("eye tracker '%1' is not a URL; give one like pupil://127.0.0.1:50020").arg(text));
  const QString scheme = url.scheme().toLower();
  if (!QFileInfo(folder).isDir())
    return fail(QStringLiteral("no plugin folder %1 (eye-tracker plugins are installed in ../plugins beside the "
                               "executable); rebuild or reinstall the workstation")
                    .arg(folder));

  QStringList known, unusable;
  for (const EyeTrackerPluginInfo& info : listEyeTrackerPlugins(folder)) {
    if (!info.problem.isEmpty()) {
      unusable.append(QStringLiteral("%1: %2").arg(QFileInfo(info.file).fileName(), info.problem));
      continue;
    }
    known.append(info.schemes);
    if (!info.schemes.contains(scheme)) continue;
    // Never unloaded: trackers made by it must not outlive its code.
    QPluginLoader loader(info.file);
    if (!loader.load())
      return fail(QStringLiteral("eye-tracker plugin %1 (for %2://) failed to load: %3; rebuild it or remove it from %4")
                      .arg(info.file, scheme, loader.errorString(), folder));
    auto* factory = qobject_cast<EyeTrackerFactory*>(loader.instance());
    if (!factory)
      return fail(QStringLiteral("eye-tracker plugin %1 does not provide %2 (%3); rebuild it")
                      .arg(info.file, QStringLiteral(FIVRS_EYE_TRACKER_FACTORY_IID), loader.errorString()));
    QString why;
    std::unique_ptr<EyeTracker> tracker = factory->create(url, &why);
    if (!tracker) return fail(QStringLiteral("eye tracker '%1': %2").arg(text, why));
    return tracker;
  }
  for (QString& k : known) k += QStringLiteral("://");
  QString message = QStringLiteral("unknown eye-tracker scheme '%1' in '%2': the plugins in %3 handle %4")
                        .arg(scheme, text, folder, known.isEmpty() ? QStringLiteral("none") : known.join(QStringLiteral(", ")));
  if (!unusable.isEmpty()) message += QStringLiteral("; unusable there: ") + unusable.join(QStringLiteral("; "));
  return fail(message);
}

}  // namespace fivrs::eyetracking
