#pragma once
// A haptic vendor's shared library loaded at run time (dlopen), so the workstation builds and runs
// without any vendor SDK: where the library is missing, or lacks a function the back-end needs,
// the back-end says so in a sentence instead of failing to link or crashing. A loaded library is
// never unloaded: vendor libraries start threads and register exit handlers that must not
// outlive their code.
#include <QString>
#include <memory>

namespace fivrs::devices {

class VendorLibrary {
 public:
  // The path the back-end loads: the environment variable's value when set (a full path or a
  // name for the loader's search), else `defaultName` (found through LD_LIBRARY_PATH, ld.so.conf).
  static QString pathFromEnvironment(const char* environmentVariable, const char* defaultName);

  // Loads `path` (RTLD_NOW | RTLD_LOCAL); null with *error saying what failed and what to do.
  // `sdkName` ("OpenHaptics") and `environmentVariable` go into that sentence.
  static std::shared_ptr<VendorLibrary> load(const QString& path, const QString& sdkName,
                                             const char* environmentVariable, QString* error);

  const QString& path() const { return path_; }

  // The function `name`, cast to the declared type; false with *error (naming the library and the
  // function) when the library does not export it. resolveOptional leaves `fn` null silently.
  template <typename F> bool resolve(const char* name, F*& fn, QString* error) const {
    fn = reinterpret_cast<F*>(symbol(name));
    if (!fn && error) *error = missingSymbol(name);
    return fn != nullptr;
  }
  template <typename F> void resolveOptional(const char* name, F*& fn) const {
    fn = reinterpret_cast<F*>(symbol(name));
  }

 private:
  VendorLibrary(void* handle, QString path, QString sdkName) : handle_(handle), path_(std::move(path)), sdk_(std::move(sdkName)) {}
  void* symbol(const char* name) const;
  QString missingSymbol(const char* name) const;

  void* handle_;
  QString path_;
  QString sdk_;
};

}  // namespace fivrs::devices
