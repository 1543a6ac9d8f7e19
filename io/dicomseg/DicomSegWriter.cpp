#include "DicomSegWriter.h"

#include <cstdio>
#include <memory>
#include <vector>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmfg/fgderimg.h>
#include <dcmtk/dcmfg/fgfracon.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>
#include <dcmtk/dcmiod/cielabutil.h>
#include <dcmtk/dcmiod/iodreferences.h>
#include <dcmtk/dcmseg/segdoc.h>
#include <dcmtk/dcmseg/segment.h>

#include "SegTerminology.h"
#include "SourceSeries.h"
#include "core/SegmentationResampler.h"
#include "io/dicom/DicomLibraries.h"

namespace fivrs::dicomseg {
namespace {

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

CodeSequenceMacro code(const SegCode& c) { return CodeSequenceMacro(c.value.c_str(), c.scheme.c_str(), c.meaning.c_str()); }

// Fails with the writer's standard sentence around DCMTK's own words.
bool failed(const OFCondition& c, const std::string& what, const std::string& outPath, std::string* error) {
  if (c.good()) return false;
  *error = "cannot write DICOM SEG '" + outPath + "': " + what + " (" + c.text() + ")";
  return true;
}

// The mask of one segment in one slice (Rows x Columns bytes, 1 inside); false when empty.
bool sliceMask(const Segmentation& s, const Segment& seg, int k, std::vector<Uint8>* mask) {
  const ImageGeometry& g = s.geometry();
  const std::size_t plane = static_cast<std::size_t>(g.dims[0]) * static_cast<std::size_t>(g.dims[1]);
  const auto* labels = s.layer(seg.layer).data<std::uint8_t>() + plane * static_cast<std::size_t>(k);
  mask->assign(plane, 0);
  bool any = false;
  for (std::size_t i = 0; i < plane; ++i)
    if (labels[i] == seg.labelValue) (*mask)[i] = 1, any = true;
  return any;
}

bool checkSegmentation(const Segmentation& s, const std::string& outPath, std::string* error) {
  const ImageGeometry& g = s.geometry();
  if (s.layerCount() == 0 || s.segments().empty()) {
    *error = "cannot write DICOM SEG '" + outPath + "': the segmentation has no segments";
    return false;
  }
  if (g.dims[0] < 1 || g.dims[1] < 1 || g.dims[0] > 65535 || g.dims[1] > 65535) {
    *error = "cannot write DICOM SEG '" + outPath + "': a slice of " + std::to_string(g.dims[0]) + "x" +
             std::to_string(g.dims[1]) + " voxels does not fit a DICOM frame";
    return false;
  }
  for (const Segment& seg : s.segments())
    if (seg.layer < 0 || seg.layer >= s.layerCount() || seg.labelValue < 1 || seg.labelValue > 255) {
      *error = "cannot write DICOM SEG '" + outPath + "': segment '" + seg.name + "' has layer " +
               std::to_string(seg.layer) + " / label " + std::to_string(seg.labelValue) + ", which the segmentation does not hold";
      return false;
    }
  if (s.segments().size() > 65535) {
    *error = "cannot write DICOM SEG '" + outPath + "': more than 65535 segments";
    return false;
  }
  return true;
}

// Shared by every frame: the grid's in-plane spacing, thickness and orientation.
bool addSharedGroups(DcmSegmentation& doc, const ImageGeometry& g, const std::string& outPath, std::string* error) {
  FGPixelMeasures measures;
  // DICOM's PixelSpacing is [between rows, between columns] = [spacing j, spacing i].
  measures.setPixelSpacing((num(g.spacing[1]) + "\\" + num(g.spacing[0])).c_str());
  measures.setSliceThickness(num(g.spacing[2]).c_str());
  measures.setSpacingBetweenSlices(num(g.spacing[2]).c_str());
  FGPlaneOrientationPatient orientation;
  const auto& d = g.direction;  // column c is index axis c
  orientation.setImageOrientationPatient(num(d[0]).c_str(), num(d[3]).c_str(), num(d[6]).c_str(), num(d[1]).c_str(),
                                         num(d[4]).c_str(), num(d[7]).c_str());
  return !failed(doc.addForAllFrames(measures), "pixel measures", outPath, error) &&
         !failed(doc.addForAllFrames(orientation), "plane orientation", outPath, error);
}

bool addSegments(DcmSegmentation& doc, const Segmentation& s, const SegWriteOptions& options,
                 const std::string& outPath, std::vector<Uint16>* numbers, std::string* error) {
  for (const Segment& seg : s.segments()) {
    const auto tags = options.slicerTags.find(seg.id);
    const SegTerms terms = tags == options.slicerTags.end() ? genericTerms() : termsFromSlicerTags(tags->second);
    DcmSegment* segment = nullptr;
    const std::string label = seg.name.empty() ? "Segment " + std::to_string(numbers->size() + 1) : seg.name;
    if (failed(DcmSegment::create(segment, label.c_str(), code(terms.category), code(terms.type), DcmSegTypes::SAT_MANUAL),
               "segment '" + label + "'", outPath, error))
      return false;
    double L = 0, a = 0, b = 0;
    IODCIELabUtil::rgb2DicomLab(L, a, b, seg.color.r, seg.color.g, seg.color.b);
    segment->setRecommendedDisplayCIELabValue(static_cast<Uint16>(L + 0.5), static_cast<Uint16>(a + 0.5),
                                              static_cast<Uint16>(b + 0.5));
    Uint16 number = 0;
    if (failed(doc.addSegment(segment, number), "segment '" + label + "'", outPath, error)) {
      delete segment;
      return false;
    }
    numbers->push_back(number);
  }
  return true;
}

// The frames of every segment, slice by slice, each with its position, its place in the
// dimension index (segment number, slice) and the source image it derives from.
bool addFrames(DcmSegmentation& doc, const Segmentation& s, const SourceSeries& source,
               const std::vector<Uint16>& numbers, const std::string& outPath, std::string* error) {
  const ImageGeometry& g = s.geometry();
  std::vector<Uint8> mask;
  for (std::size_t si = 0; si < s.segments().size(); ++si) {
    for (int k = 0; k < g.dims[2]; ++k) {
      if (!sliceMask(s, s.segments()[si], k, &mask)) continue;
      const SourceSlice& slice = source.slices[static_cast<std::size_t>(k)];
      const Vec3 p = slice.present ? slice.position : g.indexToPhysical({0, 0, double(k)});
      FGPlanePosPatient position;
      position.setImagePositionPatient(num(p[0]).c_str(), num(p[1]).c_str(), num(p[2]).c_str());
      FGFrameContent content;
      content.setDimensionIndexValues(numbers[si], 0);
      content.setDimensionIndexValues(static_cast<Uint32>(k + 1), 1);
      OFVector<FGBase*> groups;
      groups.push_back(&position);
      groups.push_back(&content);
      std::unique_ptr<FGDerivationImage> derivation;
      if (slice.present) {
        ImageSOPInstanceReferenceMacro* ref = nullptr;
        OFVector<Uint16> frames;
        if (slice.framesInFile > 1) frames.push_back(static_cast<Uint16>(slice.frame + 1));
        if (failed(ImageSOPInstanceReferenceMacro::create(slice.sopClassUid.c_str(), slice.sopInstanceUid.c_str(),
                                                          frames, ref),
                   "reference to '" + slice.file + "'", outPath, error))
          return false;
        OFVector<ImageSOPInstanceReferenceMacro> refs;
        refs.push_back(*ref);
        delete ref;
        derivation.reset(DcmSegmentation::createDerivationImageFG(refs, "Segmented by the FIVRS Workstation"));
        if (derivation) groups.push_back(derivation.get());
      }
      if (failed(doc.addFrame(mask.data(), numbers[si], groups), "frame of slice " + std::to_string(k), outPath, error))
        return false;
    }
  }
  if (doc.getNumberOfFrames() == 0) {
    *error = "cannot write DICOM SEG '" + outPath + "': every segment is empty";
    return false;
  }
  return true;
}

// ReferencedSeriesSequence: every image of the source series that the SEG was made on.
void addSeriesReference(DcmSegmentation& doc, const SourceSeries& source) {
  IODReferences refs;
  for (const SourceSlice& slice : source.slices)
    if (slice.present)
      refs.add(new IODImageReference("", source.studyUid.c_str(), source.seriesUid.c_str(),
                                     slice.sopInstanceUid.c_str(), slice.sopClassUid.c_str()));
  doc.getCommonInstanceReference().addReferences(refs, source.studyUid.c_str());
}

}  // namespace

bool writeDicomSeg(const Segmentation& segmentation, const std::string& referencePath, const std::string& outPath,
                   const SegWriteOptions& options, std::string* error) {
  dicom::initDicomLibraries();
  if (!checkSegmentation(segmentation, outPath, error)) return false;
  std::vector<SourceSeries> candidates;
  if (!readSourceSeries(referencePath, &candidates, error)) return false;
  bool cropped = false;
  const SourceSeries* source = pickSeriesOnGrid(candidates, segmentation.geometry(), referencePath, &cropped, error);
  if (!source) return false;
  // A crop lies on the series' own voxels: putting it back on the whole grid moves no label.
  std::shared_ptr<Segmentation> uncropped;
  if (cropped) uncropped = resampleSegmentationOnto(segmentation, source->grid).segmentation;
  const Segmentation& whole = cropped ? *uncropped : segmentation;
  const ImageGeometry& g = whole.geometry();
  IODGeneralEquipmentModule::EquipmentInfo equipment("FIVRS", "FIVRS Workstation", "1", "1.0");
  ContentIdentificationMacro content("1", "SEGMENTATION", options.seriesDescription.c_str(), "FIVRS");
  DcmSegmentation* created = nullptr;
  if (failed(DcmSegmentation::createBinarySegmentation(created, static_cast<Uint16>(g.dims[1]),
                                                        static_cast<Uint16>(g.dims[0]), equipment, content),
             "creating the object", outPath, error))
    return false;
  std::unique_ptr<DcmSegmentation> doc(created);
  if (failed(doc->importFromSourceImage(source->firstFile.c_str()),
             "patient and study of '" + source->firstFile + "'", outPath, error))
    return false;
  char uid[100];
  doc->getSeries().setSeriesInstanceUID(dcmGenerateUniqueIdentifier(uid, SITE_SERIES_UID_ROOT));
  doc->getSeries().setSeriesDescription(options.seriesDescription.c_str());
  doc->getSeries().setSeriesNumber("300");
  IODMultiframeDimensionModule& dims = doc->getDimensions();
  const std::string organization = dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT);
  if (failed(dims.addDimensionIndex(DCM_ReferencedSegmentNumber, organization.c_str(), DCM_SegmentIdentificationSequence,
                                    "ReferencedSegmentNumber"),
             "dimension index", outPath, error) ||
      failed(dims.addDimensionIndex(DCM_ImagePositionPatient, organization.c_str(), DCM_PlanePositionSequence,
                                    "ImagePositionPatient"),
             "dimension index", outPath, error))
    return false;
  std::vector<Uint16> numbers;
  if (!addSharedGroups(*doc, g, outPath, error) || !addSegments(*doc, whole, options, outPath, &numbers, error) ||
      !addFrames(*doc, whole, *source, numbers, outPath, error))
    return false;
  addSeriesReference(*doc, *source);
  return !failed(doc->saveFile(outPath.c_str()), "saving", outPath, error);
}

}  // namespace fivrs::dicomseg
