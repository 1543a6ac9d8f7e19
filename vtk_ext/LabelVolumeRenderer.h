#pragma once
// Direct volume rendering of a Dataset for the 3D view: the segmentation's labels with each
// segment's colour/opacity/visibility, or, when there are no segments, the CT image with a bone
// preset. The voxels are not copied: VTK's image wraps the Dataset's buffers, and this object
// keeps the Dataset alive for as long as it shows it.
#include <array>
#include <memory>

#include <vtkSmartPointer.h>

#include "core/Dataset.h"

class vtkColorTransferFunction;
class vtkGPUVolumeRayCastMapper;
class vtkImageData;
class vtkPiecewiseFunction;
class vtkVolume;
class vtkVolumeProperty;

namespace fivrs {

class LabelVolumeRenderer {
 public:
  enum class Mode {
    Empty,   // no dataset: the volume prop is hidden
    Labels,  // segmentation layer 0, one colour per label value
    Image,   // the image volume with a bone transfer function (HU > 300 opaque ivory)
  };

  LabelVolumeRenderer();
  explicit LabelVolumeRenderer(std::shared_ptr<const Dataset> dataset);
  ~LabelVolumeRenderer();
  LabelVolumeRenderer(const LabelVolumeRenderer&) = delete;
  LabelVolumeRenderer& operator=(const LabelVolumeRenderer&) = delete;

  // Rebuilds the VTK image (a new texture upload on the next render). Null empties the view.
  // The Dataset's voxel buffers must not be reallocated while it is shown here.
  void setDataset(std::shared_ptr<const Dataset> dataset);
  const std::shared_ptr<const Dataset>& dataset() const { return dataset_; }
  Mode mode() const { return mode_; }

  // The prop to add to a renderer; the same object for the renderer's whole life.
  vtkVolume* volume() const;

  // Re-reads colour, opacity and visible3D of every segment into the transfer functions. Only the
  // small transfer-function textures change; the label texture is not uploaded again.
  void updateSegmentAppearance();

  // Ray step in millimetres; default (and any value <= 0) is half the smallest voxel spacing.
  void setSampleDistance(double mm);
  double sampleDistance() const { return sampleDistance_; }

  // Axis-aligned bounds of the volume in LPS millimetres (xmin, xmax, ymin, ymax, zmin, zmax),
  // taking the direction matrix into account. Empty mode: {0, -1, 0, -1, 0, -1}.
  std::array<double, 6> bounds() const;

 private:
  void buildLabelFunctions();
  void buildBoneFunctions();
  void applyGeometry(const ImageGeometry& g);

  std::shared_ptr<const Dataset> dataset_;
  Mode mode_ = Mode::Empty;
  double sampleDistance_ = 0.5;
  bool customSampleDistance_ = false;
  vtkSmartPointer<vtkImageData> image_;
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> mapper_;
  vtkSmartPointer<vtkVolumeProperty> property_;
  vtkSmartPointer<vtkColorTransferFunction> color_;
  vtkSmartPointer<vtkPiecewiseFunction> opacity_;
  vtkSmartPointer<vtkVolume> volume_;
};

}  // namespace fivrs
