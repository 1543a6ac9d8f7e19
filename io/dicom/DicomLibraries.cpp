#include "DicomLibraries.h"

#include <cstdlib>
#include <mutex>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcobject.h>
#include <dcmtk/dcmdata/dcrledrg.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>

namespace fivrs::dicom {

namespace {
bool toolkitLogging() {
  const char* log = std::getenv("FIVRS_DICOM_LOG");
  return log && *log && *log != '0';
}
}  // namespace

void initDicomLibraries() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!toolkitLogging()) OFLog::getLogger("dcmtk").setLogLevel(OFLogger::OFF_LOG_LEVEL);
    if (dcmStopParsingAfterElement.get() == DCM_UndefinedTagKey)
      dcmStopParsingAfterElement.set(DCM_PixelData);
    DcmRLEDecoderRegistration::registerCodecs();
    DJDecoderRegistration::registerCodecs();
    DJLSDecoderRegistration::registerCodecs();
  });
}

}  // namespace fivrs::dicom
