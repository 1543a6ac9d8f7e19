#include "DatasetWriter.h"

#include "FileFormats.h"

namespace fivrs {

bool writeDataset(const Dataset& d, const std::string& out, std::string* error) {
  const FileFormat* format = formatForWriting(out);
  if (!format) {
    if (error) *error = "cannot tell the output format of '" + out + "'; end it with one of " + writableEndings();
    return false;
  }
  if (format->writes == FormatContents::Segmentation && !d.segmentation) {
    if (error)
      *error = "'" + d.name + "' has no segmentation to write as " + format->description + " (" + out + "); write " +
               writableEndings(FormatContents::Image) + " instead";
    return false;
  }
  if (format->writes == FormatContents::Image && !d.image) {
    if (error) *error = "'" + d.name + "' has no image to write as " + format->description + " (" + out + ")";
    return false;
  }
  return format->write(d, out, error);
}

}  // namespace fivrs
