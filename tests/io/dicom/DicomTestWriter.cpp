#include "DicomTestWriter.h"

#include <cstdio>
#include <sstream>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcddirif.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcrleerg.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcxfer.h>

namespace fivrs::test {

namespace {

std::string joinNumbers(const double* v, int n) {
  std::ostringstream s;
  s.precision(10);
  for (int i = 0; i < n; ++i) s << (i ? "\\" : "") << v[i];
  return s.str();
}

std::string newUid() {
  char buf[100];
  dcmGenerateUniqueIdentifier(buf, SITE_INSTANCE_UID_ROOT);
  return buf;
}

bool fail(std::string* error, const std::string& what, const OFCondition& c) {
  if (error) *error = what + ": " + c.text();
  return false;
}

void putCommon(DcmItem& ds, const SynthImage& img) {
  ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 100");
  ds.putAndInsertString(DCM_SOPClassUID, img.sopClassUid.c_str());
  ds.putAndInsertString(DCM_SOPInstanceUID,
                        (img.sopInstanceUid.empty() ? newUid() : img.sopInstanceUid).c_str());
  ds.putAndInsertString(DCM_StudyInstanceUID, img.studyUid.c_str());
  ds.putAndInsertString(DCM_SeriesInstanceUID, img.seriesUid.c_str());
  ds.putAndInsertString(DCM_FrameOfReferenceUID, (img.studyUid + ".9").c_str());
  ds.putAndInsertString(DCM_Modality, img.modality.c_str());
  ds.putAndInsertString(DCM_PatientName, img.patientName.c_str());
  ds.putAndInsertString(DCM_PatientID, img.patientId.c_str());
  ds.putAndInsertString(DCM_StudyDate, "20240102");
  ds.putAndInsertString(DCM_StudyTime, "101500");
  ds.putAndInsertString(DCM_StudyID, "1");
  ds.putAndInsertString(DCM_AccessionNumber, "");
  ds.putAndInsertString(DCM_StudyDescription, "SYNTH STUDY");
  ds.putAndInsertString(DCM_SeriesDescription, img.seriesDescription.c_str());
  ds.putAndInsertString(DCM_SeriesNumber, img.seriesNumber.c_str());
  ds.putAndInsertString(DCM_InstanceNumber, std::to_string(img.instanceNumber).c_str());
}

void putImagePixelModule(DcmItem& ds, const SynthImage& img) {
  ds.putAndInsertUint16(DCM_SamplesPerPixel, 1);
  ds.putAndInsertString(DCM_PhotometricInterpretation, img.photometric.c_str());
  ds.putAndInsertUint16(DCM_Rows, static_cast<Uint16>(img.rows));
  ds.putAndInsertUint16(DCM_Columns, static_cast<Uint16>(img.columns));
  ds.putAndInsertUint16(DCM_BitsAllocated, static_cast<Uint16>(img.bitsAllocated));
  ds.putAndInsertUint16(DCM_BitsStored, static_cast<Uint16>(img.bitsStored));
  ds.putAndInsertUint16(DCM_HighBit, static_cast<Uint16>(img.bitsStored - 1));
  ds.putAndInsertUint16(DCM_PixelRepresentation, img.isSigned ? 1 : 0);
  if (img.frames > 1) ds.putAndInsertString(DCM_NumberOfFrames, std::to_string(img.frames).c_str());
}

void putPixels(DcmItem& ds, const SynthImage& img) {
  if (!img.pixelData) return;
  const long plane = static_cast<long>(img.rows) * img.columns;  // long: 65535^2 overflows int
  const long total = plane * img.frames;
  const long n = img.pixelCount >= 0 ? img.pixelCount : total;
  if (img.bitsAllocated == 8) {
    std::vector<Uint8> v(static_cast<std::size_t>(n + (n & 1)), 0);
    for (long s = 0; s < n; ++s) {
      const long f = s / plane, r = s % plane;
      v[static_cast<std::size_t>(s)] = static_cast<Uint8>(img.value(static_cast<int>(r % img.columns),
                                                                   static_cast<int>(r / img.columns), static_cast<int>(f)));
    }
    ds.putAndInsertUint8Array(DCM_PixelData, v.data(), static_cast<unsigned long>(v.size()));
  } else {
    std::vector<Uint16> v(static_cast<std::size_t>(n), 0);
    for (long s = 0; s < n; ++s) {
      const long f = s / plane, r = s % plane;
      const long x = img.value(static_cast<int>(r % img.columns), static_cast<int>(r / img.columns), static_cast<int>(f));
      v[static_cast<std::size_t>(s)] = static_cast<Uint16>(x & 0xFFFF);
    }
    ds.putAndInsertUint16Array(DCM_PixelData, v.data(), static_cast<unsigned long>(v.size()));
  }
}

}  // namespace

bool writeImage(const SynthImage& img, const std::string& path, int transferSyntax, bool datasetOnly,
                std::string* error) {
  DcmFileFormat ff;
  DcmDataset& ds = *ff.getDataset();
  putCommon(ds, img);
  ds.putAndInsertString(DCM_ImageType, "ORIGINAL\\PRIMARY\\AXIAL");
  if (!img.echoNumber.empty()) ds.putAndInsertString(DCM_EchoNumbers, img.echoNumber.c_str());
  if (img.writePosition) {
    ds.putAndInsertString(DCM_ImagePositionPatient, joinNumbers(img.position.data(), 3).c_str());
    ds.putAndInsertString(DCM_ImageOrientationPatient, joinNumbers(img.orientation.data(), 6).c_str());
  }
  ds.putAndInsertString(DCM_PixelSpacing, joinNumbers(img.pixelSpacing.data(), 2).c_str());
  ds.putAndInsertString(DCM_SliceThickness, "99");  // deliberately wrong: never the spacing
  if (img.writeRescale) {
    ds.putAndInsertString(DCM_RescaleIntercept, joinNumbers(&img.intercept, 1).c_str());
    ds.putAndInsertString(DCM_RescaleSlope, joinNumbers(&img.slope, 1).c_str());
  }
  putImagePixelModule(ds, img);
  putPixels(ds, img);
  const auto xfer = static_cast<E_TransferSyntax>(transferSyntax);
  if (xfer == EXS_RLELossless) {
    static const bool registered = (DcmRLEEncoderRegistration::registerCodecs(), true);
    (void)registered;
    const OFCondition e = ds.chooseRepresentation(xfer, nullptr);
    if (e.bad()) return fail(error, "RLE-encoding " + path, e);
  }
  if (!img.claimedFrames.empty()) ds.putAndInsertString(DCM_NumberOfFrames, img.claimedFrames.c_str());
  const OFCondition c = ff.saveFile(path.c_str(), xfer, EET_ExplicitLength, EGL_recalcGL, EPD_noChange, 0, 0,
                                    datasetOnly ? EWM_dataset : EWM_createNewMeta);
  return c.good() || fail(error, "saving " + path, c);
}

bool writeImage(const SynthImage& img, const std::string& path, std::string* error) {
  return writeImage(img, path, EXS_LittleEndianExplicit, false, error);
}

bool writeEnhancedMr(const SynthImage& src, const std::vector<std::array<double, 3>>& positions,
                     const std::string& path, std::string* error) {
  SynthImage img = src;
  img.sopClassUid = UID_EnhancedMRImageStorage;
  img.modality = "MR";
  img.frames = static_cast<int>(positions.size());
  DcmFileFormat ff;
  DcmDataset& ds = *ff.getDataset();
  putCommon(ds, img);
  ds.putAndInsertString(DCM_ImageType, "ORIGINAL\\PRIMARY\\M\\NONE");
  DcmItem* shared = nullptr;
  ds.findOrCreateSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, -2);
  DcmItem* item = nullptr;
  shared->findOrCreateSequenceItem(DCM_PixelMeasuresSequence, item, -2);
  item->putAndInsertString(DCM_PixelSpacing, joinNumbers(img.pixelSpacing.data(), 2).c_str());
  item->putAndInsertString(DCM_SliceThickness, "99");
  shared->findOrCreateSequenceItem(DCM_PlaneOrientationSequence, item, -2);
  item->putAndInsertString(DCM_ImageOrientationPatient, joinNumbers(img.orientation.data(), 6).c_str());
  shared->findOrCreateSequenceItem(DCM_PixelValueTransformationSequence, item, -2);
  item->putAndInsertString(DCM_RescaleIntercept, joinNumbers(&img.intercept, 1).c_str());
  item->putAndInsertString(DCM_RescaleSlope, joinNumbers(&img.slope, 1).c_str());
  item->putAndInsertString(DCM_RescaleType, "US");
  for (std::size_t f = 0; f < positions.size(); ++f) {
    DcmItem* frame = nullptr;
    ds.findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, frame, -2);
    frame->findOrCreateSequenceItem(DCM_PlanePositionSequence, item, -2);
    item->putAndInsertString(DCM_ImagePositionPatient, joinNumbers(positions[f].data(), 3).c_str());
    frame->findOrCreateSequenceItem(DCM_FrameContentSequence, item, -2);
    item->putAndInsertString(DCM_StackID, "1");
    item->putAndInsertUint32(DCM_InStackPositionNumber, static_cast<Uint32>(f + 1));
  }
  putImagePixelModule(ds, img);
  putPixels(ds, img);
  const OFCondition c = ff.saveFile(path.c_str(), EXS_LittleEndianExplicit);
  return c.good() || fail(error, "saving " + path, c);
}

bool writeTextReport(const std::string& seriesUid, const std::string& path, std::string* error) {
  DcmFileFormat ff;
  DcmDataset& ds = *ff.getDataset();
  SynthImage meta;
  meta.sopClassUid = UID_BasicTextSRStorage;
  meta.modality = "SR";
  meta.seriesUid = seriesUid;
  meta.seriesDescription = "DOSE REPORT";
  putCommon(ds, meta);
  ds.putAndInsertString(DCM_ValueType, "CONTAINER");
  ds.putAndInsertString(DCM_CompletionFlag, "COMPLETE");
  ds.putAndInsertString(DCM_VerificationFlag, "UNVERIFIED");
  ds.putAndInsertString(DCM_ContinuityOfContent, "SEPARATE");
  const OFCondition c = ff.saveFile(path.c_str(), EXS_LittleEndianExplicit);
  return c.good() || fail(error, "saving " + path, c);
}

bool writeDicomDir(const std::string& dir, const std::vector<std::string>& relativeFiles,
                   std::string* error) {
  DicomDirInterface ddir;
  ddir.enableInventMode(OFTrue);
  OFCondition c = ddir.createNewDicomDir(DicomDirInterface::AP_GeneralPurpose,
                                         (dir + "/DICOMDIR").c_str(), "SYNTHSET");
  if (c.bad()) return fail(error, "creating DICOMDIR", c);
  for (const std::string& f : relativeFiles) {
    c = ddir.addDicomFile(f.c_str(), dir.c_str());
    if (c.bad()) return fail(error, "adding " + f + " to the DICOMDIR", c);
  }
  c = ddir.writeDicomDir();
  return c.good() || fail(error, "writing the DICOMDIR", c);
}

bool readAllSamples(const std::string& path, std::vector<double>* samples, std::string* error) {
  DcmFileFormat ff;
  OFCondition c = ff.loadFile(path.c_str());
  if (c.bad()) return fail(error, "loading " + path, c);
  DcmDataset& ds = *ff.getDataset();
  c = ds.chooseRepresentation(EXS_LittleEndianExplicit, nullptr);
  if (c.bad()) return fail(error, "decompressing " + path, c);
  Uint16 bits = 0, pixelRep = 0;
  ds.findAndGetUint16(DCM_BitsAllocated, bits);
  ds.findAndGetUint16(DCM_PixelRepresentation, pixelRep);
  samples->clear();
  if (bits == 8) {
    const Uint8* p = nullptr;
    unsigned long n = 0;
    if ((c = ds.findAndGetUint8Array(DCM_PixelData, p, &n)).bad()) return fail(error, "pixels of " + path, c);
    samples->assign(p, p + n);
  } else {
    const Uint16* p = nullptr;
    unsigned long n = 0;
    if ((c = ds.findAndGetUint16Array(DCM_PixelData, p, &n)).bad()) return fail(error, "pixels of " + path, c);
    for (unsigned long i = 0; i < n; ++i)
      samples->push_back(pixelRep ? static_cast<double>(static_cast<Sint16>(p[i])) : p[i]);
  }
  return true;
}

}  // namespace fivrs::test
