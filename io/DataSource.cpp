#include "DataSource.h"

#include <filesystem>

#include "DemoTemporalBone.h"
#include "FileFormats.h"

namespace fivrs {

LoadResult loadDataSource(const std::string& path, const LoadOptions& options) {
  LoadResult r;
  r.path = path;
  if (isDemoUri(path)) {
    r.format = "demo";
    DemoOptions demo;
    std::string why;
    if (!parseDemoUri(path, &demo, &why)) {
      r.error = why;
      return r;
    }
    r.datasets.push_back(makeDemoTemporalBone(demo));
    return r;
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    r.error = "cannot open '" + path + "': no such file or folder; check the path";
    return r;
  }
  if (const FileFormat* format = formatForReading(path)) return format->read(path, options);
  r.error = "cannot read '" + path + "': not a format the workstation knows (" + readableFormats() +
            "); check the file, or convert it to NRRD or NIfTI";
  return r;
}

}  // namespace fivrs
