#include "VendorLibrary.h"

#include <dlfcn.h>

#include <QCoreApplication>

namespace fivrs::devices {

QString VendorLibrary::pathFromEnvironment(const char* environmentVariable, const char* defaultName) {
  const QString fromEnv = qEnvironmentVariable(environmentVariable).trimmed();
  return fromEnv.isEmpty() ? QString::fromUtf8(defaultName) : fromEnv;
}

std::shared_ptr<VendorLibrary> VendorLibrary::load(const QString& path, const QString& sdkName,
                                                   const char* environmentVariable, QString* error) {
  const QByteArray file = path.toLocal8Bit();
  void* handle = ::dlopen(file.constData(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    if (error)
      *error = QCoreApplication::translate("VendorLibrary",
                                           "The %1 library '%2' could not be loaded (%3). Install the vendor's "
                                           "driver and SDK run-time, or set %4 to the library's full path.")
                   .arg(sdkName, path, why ? QString::fromLocal8Bit(why) : QStringLiteral("unknown error"),
                        QString::fromLatin1(environmentVariable));
    return nullptr;
  }
  return std::shared_ptr<VendorLibrary>(new VendorLibrary(handle, path, sdkName));
}

void* VendorLibrary::symbol(const char* name) const {
  ::dlerror();
  return ::dlsym(handle_, name);
}

QString VendorLibrary::missingSymbol(const char* name) const {
  return QCoreApplication::translate("VendorLibrary",
                                     "The %1 library '%2' has no function %3: it is not the %1 library, or a "
                                     "version too old for the workstation. Install a current %1 run-time.")
      .arg(sdk_, path_, QString::fromLatin1(name));
}

}  // namespace fivrs::devices
