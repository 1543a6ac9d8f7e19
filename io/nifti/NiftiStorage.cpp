#include "NiftiStorage.h"

#include <itkNiftiImageIO.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <vector>

#include "io/common/MemoryGuard.h"

namespace fivrs {

namespace {
bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

std::optional<ScalarType> toScalarType(itk::IOComponentEnum c) {
  using C = itk::IOComponentEnum;
  switch (c) {
    case C::UCHAR: return ScalarType::UInt8;
    case C::CHAR: return ScalarType::Int8;
    case C::USHORT: return ScalarType::UInt16;
    case C::SHORT: return ScalarType::Int16;
    case C::UINT: return ScalarType::UInt32;
    case C::INT: return ScalarType::Int32;
    case C::FLOAT: return ScalarType::Float32;
    case C::DOUBLE: return ScalarType::Float64;
    default: return std::nullopt;
  }
}

itk::IOComponentEnum toItk(ScalarType t) {
  using C = itk::IOComponentEnum;
  switch (t) {
    case ScalarType::UInt8: return C::UCHAR;
    case ScalarType::Int8: return C::CHAR;
    case ScalarType::UInt16: return C::USHORT;
    case ScalarType::Int16: return C::SHORT;
    case ScalarType::UInt32: return C::UINT;
    case ScalarType::Int32: return C::INT;
    case ScalarType::Float32: return C::FLOAT;
    case ScalarType::Float64: return C::DOUBLE;
  }
  return C::UCHAR;
}
// The voxels must all be in the file: ITK reads a short file without complaint and leaves
// zeros. Returns the bytes the header says precede the voxels.
std::optional<std::uint64_t> uncompressedVoxelOffset(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files too
  if (!f) return std::nullopt;
  char header[112];
  const int got = gzread(f, header, sizeof header);
  gzclose_r(f);
  if (got != int(sizeof header)) return std::nullopt;
  std::int32_t sizeofHdr;
  float offset;
  std::memcpy(&sizeofHdr, header, 4);
  std::memcpy(&offset, header + 108, 4);
  if (sizeofHdr != 348) {  // the other byte order
    std::reverse(reinterpret_cast<char*>(&offset), reinterpret_cast<char*>(&offset) + 4);
  }
  return offset >= 352 ? std::uint64_t(offset) : std::uint64_t(352);
}
// ITK reads a .nii.gz whose stream ends early without complaint and leaves zeros: inflate the
// whole stream once (checking its CRC) and count what it holds. Returns the uncompressed size,
// or nullopt with *why set when the stream is damaged.
std::optional<std::uint64_t> gzipPayloadSize(const std::string& path, std::string* why) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) { *why = "cannot open"; return std::nullopt; }
  gzbuffer(f, 1 << 17);
  std::vector<char> scratch(1 << 20);
  std::uint64_t total = 0;
  int n;
  while ((n = gzread(f, scratch.data(), static_cast<unsigned>(scratch.size()))) > 0) total += std::uint64_t(n);
  int code = Z_OK;
  const char* message = gzerror(f, &code);
  if (n < 0 || code != Z_OK) {
    *why = message ? message : "damaged gzip stream";
    gzclose_r(f);
    return std::nullopt;
  }
  gzclose_r(f);
  return total;
}
}  // namespace

bool isNiftiPath(const std::string& path) { return endsWith(path, ".nii") || endsWith(path, ".nii.gz"); }

LoadResult readNifti(const std::string& path) {
  LoadResult r;
  r.path = path;
  r.format = "nifti";
  try {
    auto io = itk::NiftiImageIO::New();
    if (!io->CanReadFile(path.c_str())) {
      r.error = path + ": not a NIfTI-1 file (no valid header); check the file is .nii/.nii.gz and not damaged";
      return r;
    }
    io->SetFileName(path);
    io->ReadImageInformation();
    const unsigned n = io->GetNumberOfDimensions();
    if (n < 1 || n > 3 || io->GetNumberOfComponents() != 1) {
      r.error = path + ": " + std::to_string(n) + "-D image with " + std::to_string(io->GetNumberOfComponents()) +
                " components; only scalar 1-D to 3-D volumes can be opened";
      return r;
    }
    const auto type = toScalarType(io->GetComponentType());
    if (!type) {
      r.error = path + ": unsupported voxel type " + itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType());
      return r;
    }
    ImageGeometry g;
    g.dims = {1, 1, 1};
    for (unsigned a = 0; a < n; ++a) {
      g.dims[a] = static_cast<int>(io->GetDimensions(a));
      g.spacing[a] = io->GetSpacing(a);
      g.origin[a] = io->GetOrigin(a);
      const auto dir = io->GetDirection(a);
      for (unsigned row = 0; row < 3; ++row) g.direction[row * 3 + a] = row < dir.size() ? dir[row] : (row == a ? 1 : 0);
    }
    const auto bytes = checkedVolumeBytes(g.dims[0], g.dims[1], g.dims[2], scalarSize(*type));
    std::string memoryError;
    if (!bytes || !checkAllocation(*bytes, path, &memoryError)) {
      r.error = bytes ? memoryError : path + ": header sizes overflow; the header is damaged";
      return r;
    }
    {
      const auto offset = uncompressedVoxelOffset(path);
      std::error_code ec;
      std::string why;
      std::optional<std::uint64_t> size;
      if (endsWith(path, ".gz")) size = gzipPayloadSize(path, &why);
      else size = std::filesystem::file_size(path, ec);
      if (!size) {
        r.error = path + ": the compressed data is damaged (" + why + "); the file is truncated or corrupt";
        return r;
      }
      const std::uint64_t fileSize = *size;
      if (offset && !ec && fileSize < *offset + *bytes) {
        r.error = path + ": the header declares " + formatByteCount(*bytes) + " of voxels but the file holds only " +
                  formatByteCount(fileSize > *offset ? fileSize - *offset : 0) + "; the file is truncated";
        return r;
      }
    }
    auto d = std::make_shared<Dataset>();
    d->image = std::make_shared<Volume>(g, *type);
    // ImageIO reads only its IORegion, which starts empty: ask for the whole image.
    itk::ImageIORegion region(n);
    for (unsigned a = 0; a < n; ++a) {
      region.SetIndex(a, 0);
      region.SetSize(a, static_cast<itk::SizeValueType>(g.dims[a]));
    }
    io->SetIORegion(region);
    io->Read(d->image->bytes().data());
    d->id = std::filesystem::path(path).filename().string();
    d->name = d->id.substr(0, d->id.find('.'));
    d->description = "NIfTI volume";
    d->modality = "";
    d->sourcePath = path;
    d->format = "nifti";
    r.datasets.push_back(d);
  } catch (const itk::ExceptionObject& e) {
    r.datasets.clear();
    r.error = path + ": cannot read the NIfTI file (" + std::string(e.GetDescription()) + "); it may be truncated";
  }
  return r;
}

bool writeNifti(const Volume& v, const std::string& path, std::string* error) {
  try {
    auto io = itk::NiftiImageIO::New();
    io->SetNumberOfDimensions(3);
    const ImageGeometry& g = v.geometry();
    for (unsigned a = 0; a < 3; ++a) {
      io->SetDimensions(a, static_cast<itk::SizeValueType>(g.dims[a]));
      io->SetSpacing(a, g.spacing[a]);
      io->SetOrigin(a, g.origin[a]);
      io->SetDirection(a, std::vector<double>{g.direction[0 * 3 + a], g.direction[1 * 3 + a], g.direction[2 * 3 + a]});
    }
    io->SetComponentType(toItk(v.scalarType()));
    io->SetPixelType(itk::IOPixelEnum::SCALAR);
    io->SetNumberOfComponents(1);
    io->SetUseCompression(endsWith(path, ".gz"));
    io->SetFileName(path);
    io->WriteImageInformation();
    io->Write(v.bytes().data());
    return true;
  } catch (const itk::ExceptionObject& e) {
    if (error) *error = path + ": cannot write NIfTI (" + std::string(e.GetDescription()) + "); check the folder is writable";
    return false;
  }
}

}  // namespace fivrs
