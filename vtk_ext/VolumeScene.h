#pragma once
// The 3D scene of a Dataset, shared by the workstation's 3D view, fivrs-cli render and the
// benchmarks so all of them draw the same picture: one vtkVolume on VTK's GPU ray-cast mapper,
// fed with the packed volume of SurfaceFieldBuilder and drawn by the IsoSurfaceShader
// replacements (label iso-surfaces, optionally over the CT, or CT DVR with a preset).
//
// Voxel changes (drilling) go through updateVoxels(box): the CPU repacks that box and the next
// render uploads only it (PartialTextureUploader). Segment colour/visibility/opacity edits and
// every setting except the mode and the smoothing method/N are uniforms: no upload at all.
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>

#include "IsoSurfaceShader.h"
#include "PartialTextureUploader.h"
#include "render/RenderSettings.h"
#include "render/SurfaceFieldBuilder.h"
#include "core/Dataset.h"

class vtkGPUVolumeRayCastMapper;
class vtkRenderPass;
class vtkImageData;
class vtkObject;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

namespace fivrs {

class VolumeScene {
 public:
  // What is drawn. The requested RenderMode falls back to what the data set has: a label-only
  // file cannot show CT, a CT without segments cannot show labels.
  enum class Mode { Empty, Labels, LabelsOverCt, Dvr };

  VolumeScene();
  ~VolumeScene();
  VolumeScene(const VolumeScene&) = delete;
  VolumeScene& operator=(const VolumeScene&) = delete;

  // Packs the data set (one whole upload on the next render). Null empties the scene. The
  // Dataset is kept alive while shown; its buffers may change only through updateVoxels().
  void setDataset(std::shared_ptr<const Dataset> dataset);
  const std::shared_ptr<const Dataset>& dataset() const { return dataset_; }

  void setSettings(const RenderSettings& settings);
  const RenderSettings& settings() const { return settings_; }
  Mode mode() const { return mode_; }
  bool hasLabels() const;
  bool hasIntensity() const { return hasIntensity_; }

  // Re-reads colour, opacity and visible3D of every segment (uniforms only).
  void updateSegmentAppearance();
  // Voxels (labels, occupancy or image) changed inside box: repack it now, upload it at the next
  // render. The box is in voxel indices of the data set's grid.
  void updateVoxels(const VoxelBox& box);
  // The drill's shadow on the anatomy (LPS mm).
  void setToolShadow(const ToolShadow& tool);
  // What the pixels hold (the recording cameras' segmentation and depth images); a uniform.
  void setOutput(IsoSurfaceShader::Output output, double depthRangeMm = 2000.0) { shader_.setOutput(output, depthRangeMm); }

  // The prop to add to a renderer; the same object for the scene's whole life.
  vtkVolume* volume() const;
  // The render pass to give that renderer (vtkRenderer::SetPass): VTK's usual steps, with the
  // shadow map rendered first when the settings ask for one (ShadowMapPass.h).
  vtkRenderPass* shadowPass() const;
  vtkGPUVolumeRayCastMapper* mapper() const;
  // Ray step in mm actually used (settings' value, or half the smallest spacing).
  double sampleDistance() const;
  // Axis-aligned LPS bounds {xmin, xmax, ymin, ymax, zmin, zmax}; Empty: {0, -1, 0, -1, 0, -1}.
  std::array<double, 6> bounds() const;

  PartialTextureUploader& uploader() { return *uploader_; }
  const SurfaceFieldBuilder& field() const { return field_; }
  // Uploads pending boxes now (context must be current; the scene does it by itself at render).
  void flushUploads();

  // Scene setup shared by every front. The default view of 3D Slicer: from anterior (camera on
  // -y), superior up, the whole volume in view (a head-sized box when empty).
  void resetCamera(vtkRenderer* renderer) const;
  static void applyBackground(vtkRenderer* renderer, Background background);

 private:
  Mode resolveMode(RenderMode requested) const;
  SurfaceFieldBuilder::Options fieldOptions() const;
  void applyGeometry(const ImageGeometry& g);
  void applyShaderState();
  std::vector<std::pair<int, int>> segmentKeys() const;  // (layer, label value) per segment
  void onRenderStart(vtkObject*, unsigned long, void*);
  void onRenderEnd(vtkObject*, unsigned long, void*);

  std::shared_ptr<const Dataset> dataset_;
  RenderSettings settings_;
  Mode mode_ = Mode::Empty;
  bool hasIntensity_ = false;
  ToolShadow tool_;
  SurfaceFieldBuilder field_;
  vtkSmartPointer<vtkImageData> image_;
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> mapper_;
  vtkSmartPointer<vtkVolumeProperty> property_;
  vtkSmartPointer<vtkPiecewiseFunction> opacity_;
  vtkSmartPointer<vtkVolume> volume_;
  std::unique_ptr<PartialTextureUploader> uploader_;
  IsoSurfaceShader shader_;
  vtkSmartPointer<vtkRenderPass> shadowPass_;
  std::vector<std::pair<int, int>> packedSegments_;  // the segment list the field was packed with
  unsigned long startTag_ = 0, endTag_ = 0;
};

}  // namespace fivrs
