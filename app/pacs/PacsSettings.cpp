#include "PacsSettings.h"

#include <QObject>
#include <QSettings>
#include <QStandardPaths>

namespace fivrs {

PacsSettings PacsSettings::load(QSettings& s) {
  PacsSettings p;
  s.beginGroup("pacs");
  const int n = s.beginReadArray("servers");
  for (int i = 0; i < n; ++i) {
    s.setArrayIndex(i);
    PacsServerEntry e;
    e.name = s.value("name").toString();
    e.server.aeTitle = s.value("aeTitle").toString().toStdString();
    e.server.host = s.value("host").toString().toStdString();
    e.server.port = static_cast<uint16_t>(s.value("port", 104).toInt());
    p.servers.push_back(e);
  }
  s.endArray();
  p.current = s.value("current", 0).toInt();
  p.aeTitle = s.value("aeTitle", p.aeTitle).toString();
  p.storagePort = s.value("storagePort", p.storagePort).toInt();
  p.receivePushes = s.value("receivePushes", false).toBool();
  p.storeFolder = s.value("storeFolder").toString();
  p.timeoutSeconds = s.value("timeoutSeconds", p.timeoutSeconds).toInt();
  s.endGroup();
  return p;
}

void PacsSettings::save(QSettings& s) const {
  s.beginGroup("pacs");
  s.remove("");
  s.beginWriteArray("servers", static_cast<int>(servers.size()));
  for (int i = 0; i < static_cast<int>(servers.size()); ++i) {
    s.setArrayIndex(i);
    s.setValue("name", servers[i].name);
    s.setValue("aeTitle", QString::fromStdString(servers[i].server.aeTitle));
    s.setValue("host", QString::fromStdString(servers[i].server.host));
    s.setValue("port", servers[i].server.port);
  }
  s.endArray();
  s.setValue("current", current);
  s.setValue("aeTitle", aeTitle);
  s.setValue("storagePort", storagePort);
  s.setValue("receivePushes", receivePushes);
  s.setValue("storeFolder", storeFolder);
  s.setValue("timeoutSeconds", timeoutSeconds);
  s.endGroup();
}

pacs::LocalAe PacsSettings::local() const {
  pacs::LocalAe l;
  l.aeTitle = aeTitle.toStdString();
  l.storagePort = static_cast<uint16_t>(storagePort);
  l.timeoutSeconds = timeoutSeconds;
  return l;
}

const PacsServerEntry* PacsSettings::currentServer() const {
  return current >= 0 && current < static_cast<int>(servers.size()) ? &servers[current] : nullptr;
}

QString PacsSettings::defaultStoreFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/dicom-store";
}

QString PacsSettings::effectiveStoreFolder() const { return storeFolder.isEmpty() ? defaultStoreFolder() : storeFolder; }

QString PacsSettings::problem() const {
  if (const std::string why = pacs::aeTitleProblem(aeTitle.toStdString()); !why.empty())
    return QObject::tr("Our AE title: %1").arg(QString::fromStdString(why));
  if (storagePort < 1 || storagePort > 65535) return QObject::tr("Our port must be 1-65535");
  for (const PacsServerEntry& e : servers) {
    const QString name = e.name.isEmpty() ? QString::fromStdString(e.server.aeTitle) : e.name;
    if (const std::string why = pacs::aeTitleProblem(e.server.aeTitle); !why.empty())
      return QObject::tr("%1: %2").arg(name, QString::fromStdString(why));
    if (e.server.host.empty()) return QObject::tr("%1: no host").arg(name);
    if (e.server.port == 0) return QObject::tr("%1: no port").arg(name);
  }
  return {};
}

}  // namespace fivrs
