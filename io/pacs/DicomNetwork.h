#pragma once
// What PacsClient and StorageScp share below DCMTK's dcmnet (private to io/pacs): the storage
// SOP classes and transfer syntaxes we accept, and DCMTK's conditions turned into sentences a
// radiographer can act on.
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmnet/dimse.h>
#include <dcmtk/ofstd/ofcond.h>
#include <dcmtk/ofstd/oflist.h>

#include <string>
#include <vector>

#include "PacsTypes.h"

namespace fivrs::pacs::detail {

// Storage SOP classes we receive (C-GET roles, the SCP): the common ones of DCMTK's list plus
// the SOP classes a skull-base workflow meets (enhanced CT/MR, segmentation), at most 120 so a
// C-GET association (whose query contexts come first) stays within DICOM's 128 contexts.
std::vector<std::string> receivedStorageClasses();
// Transfer syntaxes we accept an object in: uncompressed first, then every compressed one the
// DICOM loader decodes, so the sender never has to transcode (nor lose bits).
OFList<OFString> acceptedTransferSyntaxes();
OFList<OFString> uncompressedTransferSyntaxes();

// A failed network step as one sentence: what failed, against which server, what to do.
// `step`: "connect", "echo", "find", "get", "move", "store".
std::string networkError(const OFCondition& cond, const std::string& step, const PacsServer& server, const LocalAe& local);
// A DIMSE status that is neither success nor pending, as words ("0xA701 out of resources").
std::string dimseStatusText(Uint16 status);

}  // namespace fivrs::pacs::detail
