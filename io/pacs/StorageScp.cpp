#include "StorageScp.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/dstorscp.h>

#include "DicomNetwork.h"
#include "io/dicom/DicomLibraries.h"

namespace fivrs::pacs {

// DCMTK's storage SCP with the writing, the stop and the association bookkeeping ours.
class StorageScp::Scp : public DcmStorageSCP {
 public:
  explicit Scp(StorageScp& owner) : owner_(owner) {}

 protected:
  Uint16 checkAndProcessSTORERequest(const T_DIMSE_C_StoreRQ& /*request*/, DcmFileFormat& file) override {
    DcmDataset* dataset = file.getDataset();
    std::string error;
    if (!dataset || !owner_.folder_.write(*dataset, DcmXfer(dataset->getOriginalXfer()).getXferID(), &error)) {
      owner_.setWriteError(error.empty() ? "an object arrived without a data set" : error);
      return STATUS_STORE_Refused_OutOfResources;
    }
    owner_.stored(owner_.folder_.receivedTotal());
    return STATUS_Success;
  }
  void notifyAssociationAcknowledge() override {
    released_ = false;
    ++owner_.associations_;
  }
  void notifyReleaseRequest() override { released_ = true; }
  void notifyAssociationTermination() override { owner_.associationEnded(released_); }
  OFBool stopAfterConnectionTimeout() override { return owner_.stop_.load(); }
  OFBool stopAfterCurrentAssociation() override { return owner_.stop_.load(); }

 private:
  StorageScp& owner_;
  bool released_ = false;
};

StorageScp::StorageScp(LocalAe local, IncomingFolder& folder) : local_(std::move(local)), folder_(folder) {
  dicom::initDicomLibraries();
}

StorageScp::~StorageScp() { stop(); }

bool StorageScp::start(std::string* error) {
  if (running()) return true;
  if (local_.storagePort == 0) {
    *error = "no storage port configured for receiving (set our port)";
    return false;
  }
  scp_ = std::make_unique<Scp>(*this);
  scp_->setAETitle(local_.aeTitle.c_str());
  scp_->setPort(local_.storagePort);
  scp_->setConnectionBlockingMode(DUL_NOBLOCK);
  scp_->setConnectionTimeout(1);  // how often the loop looks at stop_
  scp_->setACSETimeout(static_cast<Uint32>(local_.timeoutSeconds));
  scp_->setDIMSETimeout(static_cast<Uint32>(local_.timeoutSeconds));
  scp_->setDIMSEBlockingMode(DIMSE_NONBLOCKING);
  scp_->setHostLookupEnabled(OFFalse);
  scp_->setOutputDirectory(folder_.root().c_str());
  for (const std::string& uid : detail::receivedStorageClasses())
    scp_->addPresentationContext(uid.c_str(), detail::acceptedTransferSyntaxes());
  const OFCondition cond = scp_->openListenPort();
  if (cond.bad()) {
    *error = "cannot receive on port " + std::to_string(local_.storagePort) + ": " + cond.text() +
             "; another program may use it (choose another port in the servers dialog)";
    scp_.reset();
    return false;
  }
  stop_ = false;
  thread_ = std::thread([this] { scp_->acceptAssociations(); });
  return true;
}

void StorageScp::stop() {
  if (!thread_.joinable()) return;
  stop_ = true;
  thread_.join();
  scp_.reset();
}

void StorageScp::stored(int total) {
  if (progress_) progress_(total);
}

void StorageScp::associationEnded(bool released) {
  if (!finished_) return;
  finished_(folder_.finish({}, released));
}

void StorageScp::setWriteError(const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (writeError_.empty()) writeError_ = error;
}

std::string StorageScp::writeError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return writeError_;
}

}  // namespace fivrs::pacs
