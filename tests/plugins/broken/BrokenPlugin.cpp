// A test fixture: an eye-tracker plugin whose metadata is fine but which cannot be loaded (it
// needs a variable no library defines, so the dynamic linker refuses it), for the loader's
// "failed to load: which file, why" error. Built into build/tests/plugin-fixtures, never into
// the application's plugin folder.
#include <QObject>

#include "plugins/EyeTracker.h"

extern "C" int fivrs_test_symbol_that_no_library_defines;

class BrokenFactory : public QObject, public fivrs::eyetracking::EyeTrackerFactory {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID FIVRS_EYE_TRACKER_FACTORY_IID FILE "broken.json")
  Q_INTERFACES(fivrs::eyetracking::EyeTrackerFactory)

 public:
  QStringList schemes() const override {
    return {QString::number(fivrs_test_symbol_that_no_library_defines)};
  }
  std::unique_ptr<fivrs::eyetracking::EyeTracker> create(const QUrl&, QString* error) const override {
    if (error) *error = QStringLiteral("never");
    return nullptr;
  }
};

#include "BrokenPlugin.moc"
