#include "SegFrameTable.h"

#include <cmath>
#include <map>
#include <memory>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>
#include <dcmtk/dcmfg/fgseg.h>
#include <dcmtk/dcmiod/cielabutil.h>
#include <dcmtk/dcmseg/segdoc.h>
#include <dcmtk/dcmseg/segment.h>
#include <dcmtk/dcmseg/segutils.h>

#include "io/dicom/DcmtkAccess.h"
#include "io/dicom/DicomLibraries.h"
#include "io/dicom/DicomScanner.h"

namespace fivrs::dicomseg {
namespace {

using dicom::getInt;
using dicom::getString;

// Bytes the pixel data of `frames` frames needs (binary frames are bit-packed end to end).
unsigned long long bytesNeeded(unsigned long long frames, int rows, int columns, int bitsAllocated) {
  const unsigned long long pixels = frames * static_cast<unsigned long long>(rows) * static_cast<unsigned long long>(columns);
  return bitsAllocated == 1 ? (pixels + 7) / 8 : pixels;
}

// The checks DCMTK's SEG reader leaves to its caller: that the frames NumberOfFrames claims are
// in the pixel data, and that the sizes are sane.
bool checkPixelData(DcmDataset& ds, const std::string& path, std::string* error) {
  const int rows = getInt(ds, DCM_Rows, 0), columns = getInt(ds, DCM_Columns, 0);
  const int frames = getInt(ds, DCM_NumberOfFrames, 0), bits = getInt(ds, DCM_BitsAllocated, 0);
  if (rows < 1 || columns < 1 || rows > 65535 || columns > 65535 || (bits != 1 && bits != 8) || frames < 1) {
    *error = "cannot read DICOM SEG '" + path + "': Rows " + std::to_string(rows) + ", Columns " +
             std::to_string(columns) + ", BitsAllocated " + std::to_string(bits) + ", NumberOfFrames " +
             std::to_string(frames) + " do not describe segmentation frames";
    return false;
  }
  DcmElement* pixels = nullptr;
  if (ds.findAndGetElement(DCM_PixelData, pixels).bad() || !pixels) {
    *error = "cannot read DICOM SEG '" + path + "': it has no pixel data";
    return false;
  }
  const unsigned long long need = bytesNeeded(static_cast<unsigned long long>(frames), rows, columns, bits);
  if (pixels->getLength() < need) {
    *error = "cannot read DICOM SEG '" + path + "': NumberOfFrames " + std::to_string(frames) + " needs " +
             std::to_string(need) + " bytes of pixel data, the file holds " + std::to_string(pixels->getLength()) +
             " (truncated or inconsistent)";
    return false;
  }
  return true;
}

SegCode codeOf(CodeSequenceMacro& macro) {
  OFString scheme, value, meaning;
  macro.getCodingSchemeDesignator(scheme);
  macro.getCodeValue(value);
  macro.getCodeMeaning(meaning);
  return {scheme.c_str(), value.c_str(), meaning.c_str()};
}

bool readSegments(DcmSegmentation& doc, SegFrameTable* table, std::map<size_t, int>* byNumber) {
  // Segment numbers are 1..N in DCMTK's model (it renumbers them in file order).
  for (size_t n = 1; n <= doc.getNumberOfSegments(); ++n) {
    DcmSegment* s = doc.getSegment(n);
    if (!s) continue;
    Segment seg;
    OFString label;
    s->getSegmentLabel(label);
    seg.name = label.empty() ? "Segment " + std::to_string(n) : label.c_str();
    seg.id = "Segment_" + std::to_string(n);
    Uint16 L = 0, a = 0, b = 0;
    if (s->getRecommendedDisplayCIELabValue(L, a, b).good()) {
      double r = 1, g = 1, bl = 1;
      IODCIELabUtil::dicomLab2RGB(r, g, bl, L, a, b);
      auto clamp = [](double v) { return v < 0 ? 0.0 : v > 1 ? 1.0 : v; };
      seg.color = {clamp(r), clamp(g), clamp(bl)};
    }
    applyTissueDefaults(seg);
    (*byNumber)[n] = static_cast<int>(table->segments.size());
    table->segments.push_back(seg);
    table->terms.push_back({codeOf(s->getSegmentedPropertyCategoryCode()), codeOf(s->getSegmentedPropertyTypeCode())});
  }
  return !table->segments.empty();
}

template <typename Group> Group* group(FGInterface& fg, Uint32 frame, DcmFGTypes::E_FGType type) {
  return dynamic_cast<Group*>(fg.get(frame, type));
}

// The plane, segment and mask of frame n; false (with *why) when the file does not say them.
bool readFrame(DcmSegmentation& doc, size_t n, const std::map<size_t, int>& byNumber, int rows, int columns,
               int threshold, SegFrame* out, std::string* why) {
  FGInterface& fg = doc.getFunctionalGroups();
  const Uint32 f = static_cast<Uint32>(n);
  auto* position = group<FGPlanePosPatient>(fg, f, DcmFGTypes::EFG_PLANEPOSPATIENT);
  auto* orientation = group<FGPlaneOrientationPatient>(fg, f, DcmFGTypes::EFG_PLANEORIENTPATIENT);
  auto* measures = group<FGPixelMeasures>(fg, f, DcmFGTypes::EFG_PIXELMEASURES);
  auto* segment = group<FGSegmentation>(fg, f, DcmFGTypes::EFG_SEGMENTATION);
  if (!position || !orientation || !measures || !segment) return *why = "no plane position, orientation, pixel measures or segment", false;
  Float64 x = 0, y = 0, z = 0;
  if (position->getImagePositionPatient(x, y, z).bad()) return *why = "no ImagePositionPatient", false;
  out->position = {x, y, z};
  Float64 o[6] = {0, 0, 0, 0, 0, 0};
  if (orientation->getImageOrientationPatient(o[0], o[1], o[2], o[3], o[4], o[5]).bad()) return *why = "no ImageOrientationPatient", false;
  for (int i = 0; i < 6; ++i) out->orientation[static_cast<std::size_t>(i)] = o[i];
  // A grid needs two orthogonal unit directions; anything else would make its index math singular.
  const double rr = o[0] * o[0] + o[1] * o[1] + o[2] * o[2], cc = o[3] * o[3] + o[4] * o[4] + o[5] * o[5];
  const double rc = o[0] * o[3] + o[1] * o[4] + o[2] * o[5];
  if (!(std::abs(rr - 1) < 1e-2) || !(std::abs(cc - 1) < 1e-2) || !(std::abs(rc) < 1e-2))
    return *why = "ImageOrientationPatient is not two orthogonal unit vectors", false;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return *why = "ImagePositionPatient is not finite", false;
  Float64 sr = 0, sc = 0;
  if (measures->getPixelSpacing(sr, 0).bad() || measures->getPixelSpacing(sc, 1).bad() || !(sr > 0) || !(sc > 0))
    return *why = "no valid PixelSpacing", false;
  out->pixelSpacing = {sr, sc};
  Uint16 number = 0;
  segment->getReferencedSegmentNumber(number);
  const auto it = byNumber.find(number);
  if (it == byNumber.end()) return *why = "segment number " + std::to_string(number) + " is not in the segment sequence", false;
  out->segment = it->second;
  const DcmIODTypes::Frame* frame = doc.getFrame(n);
  if (!frame || !frame->pixData) return *why = "its pixels are missing", false;
  const std::size_t pixels = static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns);
  std::unique_ptr<DcmIODTypes::Frame> unpacked;
  if (doc.getSegmentationType() == DcmSegTypes::ST_BINARY) {
    unpacked.reset(DcmSegUtils::unpackBinaryFrame(frame, static_cast<Uint16>(rows), static_cast<Uint16>(columns)));
    frame = unpacked.get();
  }
  if (!frame || !frame->pixData || frame->length < pixels) return *why = "its pixels are shorter than Rows x Columns", false;
  out->mask.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) out->mask[i] = frame->pixData[i] >= threshold ? 1 : 0;
  return true;
}

}  // namespace

bool isDicomSegFile(const std::string& path) {
  dicom::initDicomLibraries();
  {
    // DCMTK 3.6.7's loadFileUntilTag crashes on a deflated data set (the shared
    // transfer-syntax file): those are judged by the scanner's own header pass instead.
    DcmFileFormat meta;
    OFString xfer;
    if (meta.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_metaOnly).good() &&
        meta.getMetaInfo()->findAndGetOFString(DCM_TransferSyntaxUID, xfer).good() &&
        xfer == UID_DeflatedExplicitVRLittleEndianTransferSyntax)
      return dicom::DicomScanner::readHeader(path).sopClassUid == UID_SegmentationStorage;
  }
  DcmFileFormat ff;
  // The SOP class is among the first attributes: stop parsing right after it.
  if (ff.loadFileUntilTag(path.c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect, DCM_SOPClassUID).bad()) return false;
  std::string sopClass = getString(*ff.getDataset(), DCM_SOPClassUID);
  if (sopClass.empty()) sopClass = getString(*ff.getMetaInfo(), DCM_MediaStorageSOPClassUID);
  return sopClass == UID_SegmentationStorage;
}

bool readSegFrameTable(const std::string& path, SegFrameTable* table, std::string* error) {
  dicom::initDicomLibraries();
  DcmFileFormat ff;
  const OFCondition loaded = ff.loadFile(path.c_str());
  if (loaded.bad()) {
    *error = "cannot read DICOM SEG '" + path + "': " + loaded.text() + "; check that the file is complete";
    return false;
  }
  DcmDataset& ds = *ff.getDataset();
  if (getString(ds, DCM_SOPClassUID) != UID_SegmentationStorage) {
    *error = "cannot read DICOM SEG '" + path + "': its SOP class is not Segmentation Storage";
    return false;
  }
  if (!checkPixelData(ds, path, error)) return false;
  table->rows = getInt(ds, DCM_Rows, 0);
  table->columns = getInt(ds, DCM_Columns, 0);
  table->seriesUid = getString(ds, DCM_SeriesInstanceUID);
  table->studyUid = getString(ds, DCM_StudyInstanceUID);
  table->frameOfReferenceUid = getString(ds, DCM_FrameOfReferenceUID);
  table->seriesDescription = getString(ds, DCM_SeriesDescription);
  DcmItem* ref = nullptr;
  for (unsigned long i = 0; ds.findAndGetSequenceItem(DCM_ReferencedSeriesSequence, ref, static_cast<int>(i)).good() && ref; ++i)
    table->referencedSeriesUids.push_back(getString(*ref, DCM_SeriesInstanceUID));
  // Fractional segmentations count a voxel as inside from half the maximum on.
  const int maxFraction = getInt(ds, DCM_MaximumFractionalValue, 255);
  DcmSegmentation* loadedDoc = nullptr;
  const OFCondition read = DcmSegmentation::loadDataset(ds, loadedDoc);
  std::unique_ptr<DcmSegmentation> doc(loadedDoc);
  if (read.bad() || !doc) {
    *error = "cannot read DICOM SEG '" + path + "': " + read.text();
    return false;
  }
  std::map<size_t, int> byNumber;
  if (!readSegments(*doc, table, &byNumber)) {
    *error = "cannot read DICOM SEG '" + path + "': it defines no segments";
    return false;
  }
  const int threshold = doc->getSegmentationType() == DcmSegTypes::ST_BINARY ? 1 : std::max(1, (maxFraction + 1) / 2);
  int dropped = 0;
  std::string firstWhy;
  for (size_t n = 0; n < doc->getNumberOfFrames(); ++n) {
    SegFrame frame;
    std::string why;
    if (readFrame(*doc, n, byNumber, table->rows, table->columns, threshold, &frame, &why)) {
      table->frames.push_back(std::move(frame));
    } else {
      if (!dropped++) firstWhy = "frame " + std::to_string(n + 1) + ": " + why;
    }
  }
  if (dropped)
    table->warnings.push_back({"truncated", std::to_string(dropped) + " frame(s) of '" + path + "' were left out (" + firstWhy + ")"});
  if (table->frames.empty()) {
    *error = "cannot read DICOM SEG '" + path + "': none of its frames can be placed (" + firstWhy + ")";
    return false;
  }
  return true;
}

}  // namespace fivrs::dicomseg
