#include "EnhancedMultiframe.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <dcmtk/dcmdata/dcsequen.h>

#include "DcmtkAccess.h"

namespace fivrs::dicom {

namespace {

// Applies what one functional-group item (shared or per-frame) says about a frame.
void applyGroups(DcmItem& groups, DicomFrame* f) {
  if (DcmItem* pos = firstItem(groups, DCM_PlanePositionSequence))
    f->hasPosition = getNumbers(*pos, DCM_ImagePositionPatient, &f->position) || f->hasPosition;
  if (DcmItem* ori = firstItem(groups, DCM_PlaneOrientationSequence))
    f->hasOrientation =
        getNumbers(*ori, DCM_ImageOrientationPatient, &f->orientation) || f->hasOrientation;
  if (DcmItem* px = firstItem(groups, DCM_PixelMeasuresSequence)) {
    std::array<double, 2> ps{};
    if (getNumbers(*px, DCM_PixelSpacing, &ps) && ps[0] > 0 && ps[1] > 0) {
      f->pixelSpacing = ps;
      f->hasPixelSpacing = true;
    }
    getNumber(*px, DCM_SliceThickness, 0, &f->sliceThickness);
  }
  if (DcmItem* pv = firstItem(groups, DCM_PixelValueTransformationSequence)) {
    double slope = 1, intercept = 0;
    if (getNumber(*pv, DCM_RescaleSlope, 0, &slope) && slope != 0) f->rescaleSlope = slope;
    if (getNumber(*pv, DCM_RescaleIntercept, 0, &intercept)) f->rescaleIntercept = intercept;
  }
  if (DcmItem* fc = firstItem(groups, DCM_FrameContentSequence)) {
    const std::string temporal = getString(*fc, DCM_TemporalPositionIndex);
    if (!temporal.empty()) f->temporalKey = temporal;
    // Frames of different stacks are different acquisitions even at the same position.
    const std::string stack = getString(*fc, DCM_StackID);
    if (!stack.empty()) f->acquisitionKey = "stack " + stack;
    f->instanceNumber = getInt(*fc, DCM_InStackPositionNumber, f->instanceNumber);
  }
  if (DcmItem* echo = firstItem(groups, DCM_MREchoSequence)) {
    const std::string te = getString(*echo, DCM_EffectiveEchoTime);
    if (!te.empty()) f->echoKey = te;
  }
}

}  // namespace

bool EnhancedMultiframe::isEnhanced(DcmItem& dataset) {
  return dataset.tagExists(DCM_PerFrameFunctionalGroupsSequence) ||
         dataset.tagExists(DCM_SharedFunctionalGroupsSequence);
}

bool EnhancedMultiframe::readFrames(DcmItem& dataset, int claimedFrames, DicomFile* file, std::string* why) {
  // Top-level values first: some writers put rescale or spacing there as well.
  DicomFrame base;
  base.hasPixelSpacing = getNumbers(dataset, DCM_PixelSpacing, &base.pixelSpacing);
  if (!getNumber(dataset, DCM_RescaleSlope, 0, &base.rescaleSlope) || base.rescaleSlope == 0)
    base.rescaleSlope = 1;
  getNumber(dataset, DCM_RescaleIntercept, 0, &base.rescaleIntercept);
  if (DcmItem* shared = firstItem(dataset, DCM_SharedFunctionalGroupsSequence))
    applyGroups(*shared, &base);

  DcmSequenceOfItems* perFrame = nullptr;
  dataset.findAndGetSequence(DCM_PerFrameFunctionalGroupsSequence, perFrame);
  const unsigned long items = perFrame ? perFrame->card() : 0;
  if (perFrame && items != static_cast<unsigned long>(claimedFrames)) {
    *why = "PerFrameFunctionalGroupsSequence has " + std::to_string(items) +
           " items but NumberOfFrames is " + std::to_string(claimedFrames);
    return false;
  }
  file->frames.assign(static_cast<std::size_t>(file->numberOfFrames), base);
  for (int i = 0; i < file->numberOfFrames; ++i) {
    DicomFrame& f = file->frames[static_cast<std::size_t>(i)];
    f.frameIndex = i;
    if (perFrame) applyGroups(*perFrame->getItem(static_cast<unsigned long>(i)), &f);
  }
  return true;
}

}  // namespace fivrs::dicom
