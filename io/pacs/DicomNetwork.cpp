#include "DicomNetwork.h"

#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/cond.h>

#include <algorithm>
#include <cstdio>

namespace fivrs::pacs::detail {

std::vector<std::string> receivedStorageClasses() {
  std::vector<std::string> out;
  auto add = [&](const char* uid) {
    if (uid && std::find(out.begin(), out.end(), uid) == out.end()) out.emplace_back(uid);
  };
  for (const char* uid : {UID_CTImageStorage, UID_EnhancedCTImageStorage, UID_MRImageStorage, UID_EnhancedMRImageStorage,
                          UID_SegmentationStorage, UID_SecondaryCaptureImageStorage,
                          UID_MultiframeGrayscaleByteSecondaryCaptureImageStorage,
                          UID_MultiframeGrayscaleWordSecondaryCaptureImageStorage, UID_XRay3DCraniofacialImageStorage,
                          UID_RawDataStorage, UID_SpatialRegistrationStorage})
    add(uid);
  for (int i = 0; i < numberOfDcmShortSCUStorageSOPClassUIDs && out.size() < 120; ++i) add(dcmShortSCUStorageSOPClassUIDs[i]);
  return out;
}

OFList<OFString> uncompressedTransferSyntaxes() {
  OFList<OFString> l;
  l.push_back(UID_LittleEndianExplicitTransferSyntax);
  l.push_back(UID_LittleEndianImplicitTransferSyntax);
  l.push_back(UID_BigEndianExplicitTransferSyntax);
  return l;
}

OFList<OFString> acceptedTransferSyntaxes() {
  OFList<OFString> l = uncompressedTransferSyntaxes();
  for (const char* uid : {UID_DeflatedExplicitVRLittleEndianTransferSyntax, UID_JPEGProcess1TransferSyntax,
                          UID_JPEGProcess2_4TransferSyntax, UID_JPEGProcess14TransferSyntax, UID_JPEGProcess14SV1TransferSyntax,
                          UID_JPEGLSLosslessTransferSyntax, UID_JPEGLSLossyTransferSyntax, UID_JPEG2000LosslessOnlyTransferSyntax,
                          UID_JPEG2000TransferSyntax, UID_RLELosslessTransferSyntax})
    l.push_back(uid);
  return l;
}

std::string dimseStatusText(Uint16 status) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%04X", status);
  const char* what = "failed";
  if (status == STATUS_FIND_Refused_OutOfResources || (status & 0xFF00) == 0xA700) what = "the server is out of resources";
  else if (status == STATUS_FIND_Failed_IdentifierDoesNotMatchSOPClass || (status & 0xFF00) == 0xA900) what = "the query does not match what the server supports";
  else if (status == STATUS_MOVE_Failed_MoveDestinationUnknown) what = "the server does not know our AE title as a move destination";
  else if (status == STATUS_FIND_Cancel_MatchingTerminatedDueToCancelRequest) what = "cancelled";
  else if ((status & 0xF000) == 0xC000) what = "the server could not process it";
  else if (status == 0xB000) what = "some objects could not be sent";
  return std::string(hex) + " (" + what + ")";
}

std::string networkError(const OFCondition& cond, const std::string& step, const PacsServer& server, const LocalAe& local) {
  const std::string where = "PACS " + server.text() + ": " + step + " failed: ";
  const std::string ours = "'" + local.aeTitle + "'";
  // DCMTK reports a failed name lookup under more than one code; its words are stable.
  if (std::string(cond.text()).find("unknown host") != std::string::npos)
    return where + "unknown host '" + server.host + "'; check the server's host name or address";
  if (cond.code() == DULC_TCPINITERROR || cond == DUL_ASSOCIATIONREJECTED) {
    const std::string detail = cond.text();
    if (cond.code() == DULC_TCPINITERROR) {
      if (detail.find("not known") != std::string::npos || detail.find("resolve") != std::string::npos ||
          detail.find("No address") != std::string::npos)
        return where + "unknown host '" + server.host + "'; check the server's host name or address";
      if (detail.find("refused") != std::string::npos)
        return where + "nothing listens on " + server.host + ":" + std::to_string(server.port) +
               " (connection refused); check the port and that the server is running";
      if (detail.find("timed out") != std::string::npos || detail.find("Timeout") != std::string::npos)
        return where + "no answer from " + server.host + ":" + std::to_string(server.port) + " within " +
               std::to_string(local.timeoutSeconds) + " s; check the network and firewall";
      return where + "cannot connect to " + server.host + ":" + std::to_string(server.port) + " (" + detail + ")";
    }
    return where + "the server refused the association; check that its AE title is '" + server.aeTitle +
           "' and that it lists ours, " + ours + ", among its known modalities";
  }
  if (cond == DUL_PEERABORTEDASSOCIATION)
    return where + "the server aborted the association; it may not know our AE title " + ours +
           " (add it to the server's modalities, with our host and port) or it stopped";
  if (cond == DUL_NETWORKCLOSED || cond == DIMSE_READPDVFAILED || cond.code() == DULC_READTIMEOUT ||
      cond == DIMSE_NODATAAVAILABLE)
    return where +
           (cond == DIMSE_NODATAAVAILABLE || cond.code() == DULC_READTIMEOUT
                ? "no answer within " + std::to_string(local.timeoutSeconds) + " s; check that " + server.text() +
                      " is a DICOM server and that it is running"
                : std::string("the server closed the connection")) +
           (step == "get" || step == "move" ? "; what arrived is kept apart as incomplete" : "");
  if (cond == NET_EC_NoAcceptablePresentationContexts)
    return where + "the server accepts none of the services we offered for this (" + std::string(cond.text()) + ")";
  return where + cond.text();
}

}  // namespace fivrs::pacs::detail
