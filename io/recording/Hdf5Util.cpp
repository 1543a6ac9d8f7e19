#include "Hdf5Util.h"

#include <cstring>
#include <stdexcept>

#include "Lz4Filter.h"

namespace fivrs::recording {

QuietHdf5Errors::QuietHdf5Errors() {
  H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietHdf5Errors::~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }

namespace {
herr_t firstEntry(unsigned n, const H5E_error2_t* entry, void* out) {
  if (n == 0 && entry && entry->desc) *static_cast<std::string*>(out) = entry->desc;
  return 0;
}
}  // namespace

std::string hdf5ErrorText(const H5::Exception& e) {
  std::string innermost;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, firstEntry, &innermost);
  H5Eclear2(H5E_DEFAULT);
  const std::string outer = e.getDetailMsg();
  if (innermost.empty()) return outer;
  return outer.empty() ? innermost : outer + ": " + innermost;
}

H5::FileAccPropList fileAccess(bool latest) {
  registerLz4Filter();  // camera frames may be LZ4 (ChunkCompressor.h)
  H5::FileAccPropList access;
  if (latest) access.setLibverBounds(H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  H5Pset_file_locking(access.getId(), true, true);
  return access;
}

bool pathExists(const H5::H5File& file, const std::string& path) {
  // H5Lexists fails on a missing parent, so walk down from the root.
  std::size_t at = 1;
  while (at <= path.size()) {
    std::size_t slash = path.find('/', at);
    if (slash == std::string::npos) slash = path.size();
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(file.getId(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    at = slash + 1;
  }
  return true;
}

H5::Group ensureGroup(H5::H5File& file, const std::string& path) {
  std::size_t at = 1;
  while (at <= path.size()) {
    std::size_t slash = path.find('/', at);
    if (slash == std::string::npos) slash = path.size();
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(file.getId(), prefix.c_str(), H5P_DEFAULT) <= 0) file.createGroup(prefix);
    at = slash + 1;
  }
  return file.openGroup(path);
}

void writeAttribute(H5::Group& group, const char* name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::Attribute a = group.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value);
}

void writeAttribute(H5::Group& group, const char* name, int32_t value) {
  H5::Attribute a = group.createAttribute(name, H5::PredType::NATIVE_INT32, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_INT32, &value);
}

void writeAttribute(H5::Group& group, const char* name, double value) {
  H5::Attribute a = group.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_DOUBLE, &value);
}

void writeAttribute(H5::Group& group, const char* name, const int32_t* values, std::vector<hsize_t> shape) {
  H5::DataSpace space(static_cast<int>(shape.size()), shape.data());
  H5::Attribute a = group.createAttribute(name, H5::PredType::NATIVE_INT32, space);
  a.write(H5::PredType::NATIVE_INT32, values);
}

void writeAttribute(H5::Group& group, const char* name, const double* values, std::vector<hsize_t> shape) {
  H5::DataSpace space(static_cast<int>(shape.size()), shape.data());
  H5::Attribute a = group.createAttribute(name, H5::PredType::NATIVE_DOUBLE, space);
  a.write(H5::PredType::NATIVE_DOUBLE, values);
}

bool hasAttribute(const H5::Group& group, const char* name) { return group.attrExists(name); }

std::string readStringAttribute(const H5::Group& group, const char* name) {
  if (!group.attrExists(name)) throw std::runtime_error(std::string("no attribute '") + name + "'");
  H5::Attribute a = group.openAttribute(name);
  if (a.getTypeClass() != H5T_STRING)
    throw std::runtime_error(std::string("attribute '") + name + "' is not a string");
  H5::StrType type = a.getStrType();
  std::string value;
  a.read(type, value);
  // Fixed-length strings written by other tools may carry their padding.
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

std::vector<double> readNumberAttribute(const H5::Group& group, const char* name, std::size_t count) {
  if (!group.attrExists(name)) throw std::runtime_error(std::string("no attribute '") + name + "'");
  H5::Attribute a = group.openAttribute(name);
  const H5T_class_t cls = a.getTypeClass();
  if (cls != H5T_INTEGER && cls != H5T_FLOAT)
    throw std::runtime_error(std::string("attribute '") + name + "' is not a number");
  const auto n = static_cast<std::size_t>(a.getSpace().getSimpleExtentNpoints());
  if (n != count)
    throw std::runtime_error(std::string("attribute '") + name + "' has " + std::to_string(n) +
                             " values, expected " + std::to_string(count));
  std::vector<double> values(n);
  a.read(H5::PredType::NATIVE_DOUBLE, values.data());
  return values;
}

H5::StrType fixedStringType(std::size_t bytes) {
  H5::StrType type(H5::PredType::C_S1, bytes);
  type.setStrpad(H5T_STR_NULLPAD);
  type.setCset(H5T_CSET_UTF8);
  return type;
}

void copyFixed(char* field, std::size_t bytes, const std::string& text) {
  std::size_t n = text.size() < bytes ? text.size() : bytes;
  // Never cut inside a multi-byte character: back up over continuation bytes (10xxxxxx).
  if (n < text.size())
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  std::memset(field, 0, bytes);
  std::memcpy(field, text.data(), n);
}

std::vector<std::string> splitFixed(const std::vector<char>& data, std::size_t bytes, std::size_t rows) {
  std::vector<std::string> out;
  out.reserve(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const char* p = data.data() + r * bytes;
    std::size_t n = 0;
    while (n < bytes && p[n] != '\0') ++n;
    out.emplace_back(p, n);
  }
  return out;
}

}  // namespace fivrs::recording
