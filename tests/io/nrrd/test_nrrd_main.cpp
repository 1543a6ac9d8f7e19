// Entry point and fixture helpers of test_nrrd.
#include <zlib.h>

#include <QFile>

#include <fstream>
#include <iterator>

#include "NrrdTest.h"

namespace nrrdtest {

std::string dataDir() { return FIVRS_SHARED_DATA_DIR; }

std::string writeFixture(const QTemporaryDir& dir, const std::string& name, const std::string& header,
                         const std::vector<std::uint8_t>& payload) {
  const std::string path = dir.filePath(QString::fromStdString(name)).toStdString();
  std::ofstream out(path, std::ios::binary);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  return path;
}

std::vector<std::uint8_t> gzip(const std::vector<std::uint8_t>& data) {
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::vector<std::uint8_t> out(deflateBound(&z, static_cast<uLong>(data.size())) + 64);
  z.next_in = const_cast<Bytef*>(data.data());
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

std::vector<std::uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::shared_ptr<fivrs::Dataset> only(const fivrs::LoadResult& r) {
  if (!r.ok() || r.datasets.size() != 1) {
    qWarning("load of %s failed: %s", r.path.c_str(), r.error.c_str());
    return nullptr;
  }
  return r.datasets[0];
}

}  // namespace nrrdtest

QTEST_GUILESS_MAIN(TestNrrd)
