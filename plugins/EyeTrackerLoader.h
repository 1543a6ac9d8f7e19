#pragma once
// Finds the eye-tracker plugin for a URL and makes the tracker. Plugins are loaded ONLY from the
// application's own plugin folder, <folder of the executable>/../plugins (build/plugins beside
// build/bin and build/tests): never from QT_PLUGIN_PATH, the working folder or the library path,
// so a session cannot pick up code that was not installed with it.
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

#include "EyeTracker.h"

namespace fivrs::eyetracking {

// <folder of the running executable>/../plugins, cleaned (absolute).
QString applicationPluginFolder();

struct EyeTrackerPluginInfo {
  QString file;         // absolute path
  QStringList schemes;  // from its metadata
  QString problem;      // why it cannot be used ("" when it can be tried)
};

// The eye-tracker plugins in `folder` (metadata only: nothing is loaded). Files that are not Qt
// plugins, or plugins of other kinds, are listed with a problem.
std::vector<EyeTrackerPluginInfo> listEyeTrackerPlugins(const QString& folder);

// Makes the tracker for `url` ("pupil://HOST:PORT") from the plugins in
// applicationPluginFolder(). Null with *error (one line: what, which file, what to do) when the
// URL is not a URL, no plugin folder exists, no plugin handles the scheme, the plugin fails to
// load (the file and the loader's reason) or rejects the URL.
std::unique_ptr<EyeTracker> createEyeTracker(const QString& url, QString* error);
// The same from another folder (tests).
std::unique_ptr<EyeTracker> createEyeTracker(const QString& url, const QString& pluginFolder, QString* error);

}  // namespace fivrs::eyetracking
