#include "PacsClient.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/scu.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>

#include "DicomNetwork.h"
#include "IncomingFolder.h"
#include "StorageScp.h"
#include "io/dicom/DicomLibraries.h"

namespace fivrs::pacs {
namespace {

using detail::networkError;

// DcmSCU's lists of responses own pointers; this frees them whatever happens.
template <typename T>
struct ResponseList {
  OFList<T*> items;
  ~ResponseList() {
    for (T* r : items) delete r;
  }
};

void configure(DcmSCU& scu, const PacsServer& server, const LocalAe& local) {
  scu.setAETitle(local.aeTitle.c_str());
  scu.setPeerHostName(server.host.c_str());
  scu.setPeerPort(server.port);
  scu.setPeerAETitle(server.aeTitle.c_str());
  scu.setACSETimeout(static_cast<Uint32>(local.timeoutSeconds));
  scu.setDIMSEBlockingMode(DIMSE_NONBLOCKING);
  scu.setDIMSETimeout(static_cast<Uint32>(local.timeoutSeconds));
  scu.setConnectionTimeout(local.timeoutSeconds);
}

bool connect(DcmSCU& scu, const PacsServer& server, const LocalAe& local, std::string* error) {
  OFCondition cond = scu.initNetwork();
  if (cond.good()) cond = scu.negotiateAssociation();
  if (cond.bad()) {
    *error = networkError(cond, "connect", server, local);
    return false;
  }
  return true;
}

std::string get(DcmItem* d, const DcmTagKey& tag) {
  OFString v;
  return d && d->findAndGetOFString(tag, v).good() ? std::string(v.c_str()) : std::string();
}

int getInt(DcmItem* d, const DcmTagKey& tag) {
  const std::string s = get(d, tag);
  try {
    return s.empty() ? -1 : std::stoi(s);
  } catch (...) {
    return -1;
  }
}

void key(DcmDataset& d, const DcmTagKey& tag, const std::string& value = {}) {
  d.putAndInsertOFStringArray(tag, value.c_str());
}

bool isPending(Uint16 status) { return status == STATUS_Pending || status == STATUS_FIND_Pending_WarningUnsupportedOptionalKeys; }

// The final status of a C-FIND / C-GET / C-MOVE, from the last response (0xFFFF: none came).
template <typename T>
Uint16 finalStatus(const OFList<T*>& responses) {
  return responses.empty() ? 0xFFFF : responses.back()->m_status;
}

// A C-GET client whose received objects go to an IncomingFolder, with progress and cancel.
class GetScu : public DcmSCU {
 public:
  GetScu(IncomingFolder& folder, const RetrieveRequest& request, int expected)
      : folder_(folder), request_(request), expected_(expected) {}
  std::string writeError;
  bool cancelled = false;

 protected:
  OFCondition handleSTORERequest(const T_ASC_PresentationContextID presID, DcmDataset* incoming,
                                 OFBool& continueSession, Uint16& status) override {
    std::unique_ptr<DcmDataset> object(incoming);
    continueSession = OFTrue;
    status = STATUS_Success;
    if (request_.cancel && request_.cancel->load()) {
      cancelled = true;
      continueSession = OFFalse;
      status = STATUS_STORE_Refused_OutOfResources;
      return EC_Normal;
    }
    (void)presID;
    std::string error;
    // Written in the transfer syntax it arrived in (IncomingFolder falls back to the original).
    if (!object || !folder_.write(*object, DcmXfer(object->getOriginalXfer()).getXferID(), &error)) {
      writeError = error.empty() ? "an object arrived without a data set" : error;
      status = STATUS_STORE_Refused_OutOfResources;
      continueSession = OFFalse;
      return EC_Normal;
    }
    if (request_.progress) request_.progress(folder_.receivedTotal(), expected_);
    return EC_Normal;
  }

 private:
  IncomingFolder& folder_;
  const RetrieveRequest& request_;
  int expected_;
};

// A C-MOVE client that stops asking for responses once cancelled.
class MoveScu : public DcmSCU {
 public:
  explicit MoveScu(const std::atomic<bool>* cancel) : cancel_(cancel) {}
  bool cancelled = false;

 protected:
  OFCondition handleMOVEResponse(const T_ASC_PresentationContextID presID, RetrieveResponse* response,
                                 OFBool& waitForNextResponse) override {
    const OFCondition cond = DcmSCU::handleMOVEResponse(presID, response, waitForNextResponse);
    if (cancel_ && cancel_->load()) {
      cancelled = true;
      waitForNextResponse = OFFalse;
    }
    return cond;
  }

 private:
  const std::atomic<bool>* cancel_;
};

}  // namespace

PacsClient::PacsClient(PacsServer server, LocalAe local) : server_(std::move(server)), local_(std::move(local)) {
  dicom::initDicomLibraries();
}

bool PacsClient::echo(std::string* error) {
  DcmSCU scu;
  configure(scu, server_, local_);
  scu.addPresentationContext(UID_VerificationSOPClass, detail::uncompressedTransferSyntaxes());
  if (!connect(scu, server_, local_, error)) return false;
  const OFCondition cond = scu.sendECHORequest(0);
  scu.releaseAssociation();
  if (cond.bad()) {
    *error = networkError(cond, "echo", server_, local_);
    return false;
  }
  return true;
}

bool PacsClient::find(const PacsQuery& query, std::vector<PacsRecord>* results, std::string* error) {
  results->clear();
  if (query.level != QueryLevel::Series || !query.studyUid.empty()) return findAt(query, results, error);
  // Hierarchical: the studies matching the patient and study filters, then each one's series.
  PacsQuery studies = query;
  studies.level = QueryLevel::Study;
  studies.modality.clear();  // a series filter: applied below
  studies.description.clear();
  std::vector<PacsRecord> found;
  if (!findAt(studies, &found, error)) return false;
  for (const PacsRecord& study : found) {
    PacsQuery series = query;
    series.studyUid = study.studyUid;
    std::vector<PacsRecord> part;
    if (!findAt(series, &part, error)) return false;
    for (PacsRecord& r : part) {
      // Series-level answers need not repeat the patient and study: take them from the study.
      if (r.patientName.empty()) r.patientName = study.patientName;
      if (r.patientId.empty()) r.patientId = study.patientId;
      if (r.birthDate.empty()) r.birthDate = study.birthDate;
      if (r.studyDate.empty()) r.studyDate = study.studyDate;
      if (r.accessionNumber.empty()) r.accessionNumber = study.accessionNumber;
      results->push_back(std::move(r));
    }
  }
  return true;
}

bool PacsClient::findAt(const PacsQuery& q, std::vector<PacsRecord>* results, std::string* error) {
  const char* model = q.level == QueryLevel::Patient ? UID_FINDPatientRootQueryRetrieveInformationModel
                                                     : UID_FINDStudyRootQueryRetrieveInformationModel;
  DcmSCU scu;
  configure(scu, server_, local_);
  scu.addPresentationContext(model, detail::uncompressedTransferSyntaxes());
  if (!connect(scu, server_, local_, error)) return false;
  const T_ASC_PresentationContextID pc = scu.findPresentationContextID(model, "");
  if (pc == 0) {
    scu.releaseAssociation();
    *error = "PACS " + server_.text() + ": the server does not answer queries (C-FIND) at " + levelName(q.level) + " level";
    return false;
  }
  DcmDataset keys;
  key(keys, DCM_QueryRetrieveLevel, q.level == QueryLevel::Patient ? "PATIENT" : q.level == QueryLevel::Study ? "STUDY" : "SERIES");
  key(keys, DCM_PatientName, q.patientName);
  key(keys, DCM_PatientID, q.patientId);
  key(keys, DCM_PatientBirthDate, q.birthDate);
  if (q.level == QueryLevel::Patient) {
    key(keys, DCM_NumberOfPatientRelatedInstances);
  } else {
    key(keys, DCM_StudyInstanceUID, q.studyUid);
    key(keys, DCM_StudyDate, q.studyDate);
    key(keys, DCM_AccessionNumber, q.accessionNumber);
    if (q.level == QueryLevel::Study) {
      key(keys, DCM_StudyDescription, q.description);
      key(keys, DCM_ModalitiesInStudy, q.modality);
      key(keys, DCM_NumberOfStudyRelatedInstances);
    } else {
      key(keys, DCM_SeriesInstanceUID, q.seriesUid);
      key(keys, DCM_Modality, q.modality);
      key(keys, DCM_SeriesDescription, q.description);
      key(keys, DCM_NumberOfSeriesRelatedInstances);
    }
  }
  ResponseList<QRResponse> responses;
  const OFCondition cond = scu.sendFINDRequest(pc, &keys, &responses.items);
  scu.releaseAssociation();
  if (cond.bad()) {
    *error = networkError(cond, "find", server_, local_);
    return false;
  }
  const Uint16 status = finalStatus(responses.items);
  if (status != STATUS_Success) {
    *error = "PACS " + server_.text() + ": find failed: " + detail::dimseStatusText(status);
    return false;
  }
  for (QRResponse* r : responses.items) {
    if (!isPending(r->m_status) || !r->m_dataset) continue;
    DcmDataset* d = r->m_dataset;
    PacsRecord rec;
    rec.level = q.level;
    rec.patientName = get(d, DCM_PatientName);
    rec.patientId = get(d, DCM_PatientID);
    rec.birthDate = get(d, DCM_PatientBirthDate);
    rec.studyUid = get(d, DCM_StudyInstanceUID);
    rec.studyDate = get(d, DCM_StudyDate);
    rec.accessionNumber = get(d, DCM_AccessionNumber);
    if (q.level == QueryLevel::Patient) {
      rec.instances = getInt(d, DCM_NumberOfPatientRelatedInstances);
    } else if (q.level == QueryLevel::Study) {
      rec.description = get(d, DCM_StudyDescription);
      rec.modality = get(d, DCM_ModalitiesInStudy);
      rec.instances = getInt(d, DCM_NumberOfStudyRelatedInstances);
    } else {
      rec.seriesUid = get(d, DCM_SeriesInstanceUID);
      rec.modality = get(d, DCM_Modality);
      rec.description = get(d, DCM_SeriesDescription);
      rec.instances = getInt(d, DCM_NumberOfSeriesRelatedInstances);
      if (rec.studyUid.empty()) rec.studyUid = q.studyUid;
    }
    results->push_back(std::move(rec));
  }
  return true;
}

RetrieveResult PacsClient::retrieve(const RetrieveRequest& request) {
  RetrieveResult result;
  if (request.studyUid.empty()) {
    result.error = "retrieve needs a study instance UID";
    return result;
  }
  if (request.move && local_.storagePort == 0) {
    result.error = "C-MOVE needs our storage port (--port): the server sends the files to it";
    return result;
  }
  std::error_code ec;
  std::filesystem::create_directories(request.outFolder, ec);
  if (ec) {
    result.error = "cannot create the folder '" + request.outFolder + "': " + ec.message();
    return result;
  }
  // What the server holds, so that a transfer cut short is seen as such.
  PacsQuery q;
  q.level = QueryLevel::Series;
  q.studyUid = request.studyUid;
  q.seriesUid = request.seriesUid;
  std::vector<PacsRecord> listed;
  if (!findAt(q, &listed, &result.error)) return result;
  std::map<std::string, int> expected;
  int expectedTotal = 0;
  for (const PacsRecord& r : listed) {
    expected[r.seriesUid] = r.instances;
    expectedTotal = (expectedTotal < 0 || r.instances < 0) ? -1 : expectedTotal + r.instances;
  }
  if (listed.empty()) {
    result.error = "PACS " + server_.text() + ": no series of study " + request.studyUid +
                   (request.seriesUid.empty() ? "" : " with series UID " + request.seriesUid) + " on the server";
    return result;
  }

  DcmDataset keys;
  key(keys, DCM_QueryRetrieveLevel, request.seriesUid.empty() ? "STUDY" : "SERIES");
  key(keys, DCM_StudyInstanceUID, request.studyUid);
  if (!request.seriesUid.empty()) key(keys, DCM_SeriesInstanceUID, request.seriesUid);

  IncomingFolder folder(request.outFolder);
  bool transferOk = false;
  std::string error;
  if (!request.move) {
    GetScu scu(folder, request, expectedTotal);
    configure(scu, server_, local_);
    scu.setStorageMode(DCMSCU_STORAGE_DISK);  // handleSTORERequest is ours
    scu.addPresentationContext(UID_GETStudyRootQueryRetrieveInformationModel, detail::uncompressedTransferSyntaxes());
    for (const std::string& uid : detail::receivedStorageClasses())
      scu.addPresentationContext(uid.c_str(), detail::acceptedTransferSyntaxes(), ASC_SC_ROLE_SCP);
    if (connect(scu, server_, local_, &error)) {
      const T_ASC_PresentationContextID pc = scu.findPresentationContextID(UID_GETStudyRootQueryRetrieveInformationModel, "");
      ResponseList<RetrieveResponse> responses;
      const OFCondition cond = pc ? scu.sendCGETRequest(pc, &keys, &responses.items) : NET_EC_NoAcceptablePresentationContexts;
      const Uint16 status = finalStatus(responses.items);
      result.cancelled = scu.cancelled;
      if (scu.cancelled || !scu.writeError.empty()) scu.abortAssociation();
      else scu.releaseAssociation();
      if (!scu.writeError.empty()) error = scu.writeError;
      else if (scu.cancelled) error = "cancelled";
      else if (pc == 0) error = "PACS " + server_.text() + ": the server does not offer C-GET; retrieve with C-MOVE instead";
      else if (cond.bad()) error = networkError(cond, "get", server_, local_);
      else if (status != STATUS_Success) error = "PACS " + server_.text() + ": get ended with " + detail::dimseStatusText(status);
      else transferOk = true;
    }
  } else {
    StorageScp scp(local_, folder);
    scp.setProgress([&](int received) {
      if (request.progress) request.progress(received, expectedTotal);
    });
    if (scp.start(&error)) {
      MoveScu scu(request.cancel);
      configure(scu, server_, local_);
      scu.addPresentationContext(UID_MOVEStudyRootQueryRetrieveInformationModel, detail::uncompressedTransferSyntaxes());
      if (connect(scu, server_, local_, &error)) {
        const T_ASC_PresentationContextID pc = scu.findPresentationContextID(UID_MOVEStudyRootQueryRetrieveInformationModel, "");
        ResponseList<RetrieveResponse> responses;
        const OFCondition cond =
            pc ? scu.sendMOVERequest(pc, local_.aeTitle.c_str(), &keys, &responses.items) : NET_EC_NoAcceptablePresentationContexts;
        const Uint16 status = finalStatus(responses.items);
        result.cancelled = scu.cancelled;
        if (scu.cancelled) scu.abortAssociation();
        else scu.releaseAssociation();
        if (scu.cancelled) error = "cancelled";
        else if (pc == 0) error = "PACS " + server_.text() + ": the server does not offer C-MOVE; retrieve with C-GET instead";
        else if (cond.bad()) error = networkError(cond, "move", server_, local_);
        else if (status != STATUS_Success)
          error = "PACS " + server_.text() + ": move ended with " + detail::dimseStatusText(status) +
                  (status == STATUS_MOVE_Failed_MoveDestinationUnknown
                       ? "; add '" + local_.aeTitle + "' with this computer's address and port " +
                             std::to_string(local_.storagePort) + " to the server's modalities"
                       : std::string());
        else transferOk = true;
      }
      // The server's storage association may still be closing after its final response.
      scp.stop();
      if (!scp.writeError().empty()) {
        error = scp.writeError();
        transferOk = false;
      }
    }
  }
  result.series = folder.finish(expected, transferOk);
  result.ok = transferOk;
  for (const RetrievedSeries& s : result.series) {
    if (s.complete) result.files += s.files;
    else result.ok = false;
  }
  if (transferOk && !result.ok)
    error = "PACS " + server_.text() + ": the server sent fewer files than it lists; the incomplete series are kept apart";
  result.error = result.ok ? std::string() : error;
  return result;
}

bool PacsClient::store(const std::vector<std::string>& files, StoreResult* result, std::string* error) {
  *result = {};
  // Every file's SOP class and transfer syntax, to propose them before the association.
  struct Item {
    std::string path, sopClass, xfer;
  };
  std::vector<Item> items;
  std::map<std::string, std::vector<std::string>> contexts;
  for (const std::string& path : files) {
    DcmFileFormat ff;
    if (ff.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_metaOnly).bad()) {
      ++result->failed;
      result->problems.push_back(path + ": not a DICOM file with a meta header");
      continue;
    }
    Item it{path, get(ff.getMetaInfo(), DCM_MediaStorageSOPClassUID), get(ff.getMetaInfo(), DCM_TransferSyntaxUID)};
    if (it.sopClass.empty() || it.xfer.empty()) {
      ++result->failed;
      result->problems.push_back(path + ": no SOP class or transfer syntax in its meta header");
      continue;
    }
    auto& ts = contexts[it.sopClass];
    if (std::find(ts.begin(), ts.end(), it.xfer) == ts.end()) ts.push_back(it.xfer);
    items.push_back(std::move(it));
  }
  if (items.empty()) {
    *error = "nothing to send: none of the " + std::to_string(files.size()) + " file(s) is a DICOM object";
    return false;
  }
  if (contexts.size() > 120) {
    *error = "the files hold " + std::to_string(contexts.size()) + " kinds of objects; send at most 120 at a time";
    return false;
  }
  DcmSCU scu;
  configure(scu, server_, local_);
  for (const auto& [sopClass, xfers] : contexts) {
    OFList<OFString> ts;
    for (const std::string& x : xfers) ts.push_back(x.c_str());
    // Uncompressed as a fallback: DcmSCU converts when the server declines the file's own.
    for (const OFString& x : detail::uncompressedTransferSyntaxes())
      if (std::find(xfers.begin(), xfers.end(), x.c_str()) == xfers.end()) ts.push_back(x);
    scu.addPresentationContext(sopClass.c_str(), ts);
  }
  if (!connect(scu, server_, local_, error)) return false;
  for (const Item& it : items) {
    T_ASC_PresentationContextID pc = scu.findPresentationContextID(it.sopClass.c_str(), it.xfer.c_str());
    if (pc == 0) pc = scu.findAnyPresentationContextID(it.sopClass.c_str(), UID_LittleEndianExplicitTransferSyntax);
    if (pc == 0) {
      ++result->failed;
      result->problems.push_back(it.path + ": the server does not accept this kind of object (" + it.sopClass + ")");
      continue;
    }
    Uint16 status = 0;
    const OFCondition cond = scu.sendSTORERequest(pc, it.path.c_str(), nullptr, status);
    if (cond.bad()) {
      *error = networkError(cond, "store", server_, local_) + " (after " + std::to_string(result->sent) + " file(s))";
      scu.abortAssociation();
      return false;
    }
    if (status == STATUS_Success || (status & 0xF000) == 0xB000) {
      ++result->sent;
    } else {
      ++result->failed;
      result->problems.push_back(it.path + ": refused with " + detail::dimseStatusText(status));
    }
  }
  scu.releaseAssociation();
  return true;
}

}  // namespace fivrs::pacs
