#pragma once
// The PACS servers a user configured and the workstation's own DICOM identity, kept in QSettings
// across restarts (group "pacs"): servers (name, AE title, host, port), the one in use, our AE
// title and storage port (C-MOVE destination and pushes), whether pushes are accepted, the
// local store's folder and the network timeout.
#include <QString>
#include <vector>

#include "io/pacs/PacsTypes.h"

class QSettings;

namespace fivrs {

struct PacsServerEntry {
  QString name;  // what the user calls it ("Radiology PACS")
  pacs::PacsServer server;
};

struct PacsSettings {
  std::vector<PacsServerEntry> servers;
  int current = 0;  // index into servers
  QString aeTitle = "FIVRS";
  int storagePort = 11112;  // DICOM's registered port for storage SCPs is 104 (needs root): 11112 is the usual alternative
  bool receivePushes = false;
  QString storeFolder;  // empty: defaultStoreFolder()
  int timeoutSeconds = 30;

  static PacsSettings load(QSettings& settings);
  void save(QSettings& settings) const;

  pacs::LocalAe local() const;
  const PacsServerEntry* currentServer() const;
  QString effectiveStoreFolder() const;
  static QString defaultStoreFolder();  // <application data>/dicom-store
  // "" when every field is usable, else the first problem (a row of the servers dialog).
  QString problem() const;
};

}  // namespace fivrs
