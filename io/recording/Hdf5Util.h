#pragma once
// Small helpers around the HDF5 C++ API that the recorder and the reader share: quiet error
// handling with readable messages, groups by path, attributes and fixed-length strings.
#include <H5Cpp.h>

#include <array>
#include <string>
#include <vector>

namespace fivrs::recording {

// Turns HDF5's automatic error printing off on this thread while alive (HDF5 keeps the setting
// per thread in its thread-safe build): the recorder and the reader report errors themselves.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors();
  ~QuietHdf5Errors();
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

// What went wrong, for a user: the innermost entry of this thread's HDF5 error stack (it holds
// the system's reason, e.g. "errno = 28, error message = 'No space left on device'"), else the
// exception's own text. Call it in the catch block, before the next HDF5 call clears the stack.
std::string hdf5ErrorText(const H5::Exception& e);

// File access for the recorder (latest: the SWMR-capable format) and the reader: file locks are
// used, but a file system without lock support (some network shares) is not an error.
H5::FileAccPropList fileAccess(bool latest);

// The group at an absolute path, created with its parents where missing.
H5::Group ensureGroup(H5::H5File& file, const std::string& path);
bool pathExists(const H5::H5File& file, const std::string& path);

// Attributes of /metadata: UTF-8 strings, scalars and small fixed arrays.
void writeAttribute(H5::Group& group, const char* name, const std::string& value);
void writeAttribute(H5::Group& group, const char* name, int32_t value);
void writeAttribute(H5::Group& group, const char* name, double value);
void writeAttribute(H5::Group& group, const char* name, const int32_t* values, std::vector<hsize_t> shape);
void writeAttribute(H5::Group& group, const char* name, const double* values, std::vector<hsize_t> shape);
bool hasAttribute(const H5::Group& group, const char* name);
std::string readStringAttribute(const H5::Group& group, const char* name);
// Any integer or float attribute, converted; `count` values expected (throws otherwise).
std::vector<double> readNumberAttribute(const H5::Group& group, const char* name, std::size_t count);

// A NUL-padded fixed-length string type of `bytes` bytes (UTF-8).
H5::StrType fixedStringType(std::size_t bytes);
// Copies `text` into a `bytes` field, NUL-padded, cut at a UTF-8 character boundary.
void copyFixed(char* field, std::size_t bytes, const std::string& text);
// `rows` fields of `bytes` bytes each -> strings without their padding.
std::vector<std::string> splitFixed(const std::vector<char>& data, std::size_t bytes, std::size_t rows);

}  // namespace fivrs::recording
