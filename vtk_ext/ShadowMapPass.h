#pragma once
// Shadow mapping for the volume (FIVRS's shadow map, soft by percentage-closer filtering). Each
// frame, before the normal render, the scene's volume is rendered from the key light (an
// orthographic camera along the light, around the volume's bounding sphere) in the ray caster's
// depth output mode into a texture: per texel the distance of the first surface from the light,
// 24 bits packed in RGB. The normal render then looks every shaded point up in it: lit where it is
// not farther from the light than the map says, averaged over a 5x5 PCF kernel whose width
// follows RenderSettings::shadowSoftness. Opaque props (the drill) are rendered into the map's
// depth buffer first, so they cast their shadow through the map as well (the analytic tool
// shadow of the ray-marched method is then not used).
//
// The pass wraps the renderer's usual steps (vtkRenderStepsPass, or a given delegate) and takes
// part in the volume's shader build through VTK's vtkOpenGLRenderPass API while it renders: it
// adds `#define FV_SHADOW_MAP` and its uniforms (volume_dec.glsl), binds the map and sets the
// light matrix. Off (shadows off, RenderSettings::shadowMethod RayMarched, picking), it renders
// the delegate alone and the shader's ray-marched shadows apply; so do renders through another
// pass (the HMD's), where no map is bound.
#include <vtkCamera.h>
#include <vtkOpenGLRenderPass.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkWeakPointer.h>

#include <algorithm>
#include <array>


class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

namespace fivrs {

class VolumeScene;

class ShadowMapPass : public vtkOpenGLRenderPass {
 public:
  static ShadowMapPass* New();
  vtkTypeMacro(ShadowMapPass, vtkOpenGLRenderPass)

  // The scene whose volume casts and receives the shadow (must outlive the pass's renders).
  void setScene(VolumeScene* scene) { scene_ = scene; }
  // What renders the frame (default: a vtkRenderStepsPass, VTK's own pipeline).
  void setDelegate(vtkRenderPass* delegate);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader, std::string& fragmentShader,
                              vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
                           vtkOpenGLVertexArrayObject* vao = nullptr) override;

  // The last frame's map, for tests: its size (0 when none was made) and the light camera.
  int mapSize() const { return lastMapSize_; }
  vtkCamera* lightCamera() const { return lightCamera_; }
  vtkTextureObject* mapTexture() const;
  // The map's side for a renderer of w x h pixels: half its smaller side (the PCF kernel blurs
  // finer detail away, and the map is a whole ray cast of its own: at 512x512 on llvmpipe a
  // full-size map cost 2.7 frames), within 64..1024; never larger than the renderer (it renders at
  // its origin).
  static int mapSizeFor(int w, int h) { return std::clamp(std::min(w, h) / 2, std::min({64, w, h}), 1024); }

 protected:
  ShadowMapPass();
  ~ShadowMapPass() override;

 private:
  bool wanted(const vtkRenderState* s) const;
  void joinVolumeShader(vtkOpenGLRenderWindow* window);
  bool renderMap(const vtkRenderState* s, vtkOpenGLRenderWindow* window);
  bool ensureTargets(vtkOpenGLRenderWindow* window, int size);
  void placeLightCamera(vtkCamera* view);
  void updateViewToShadow(vtkCamera* view);

  VolumeScene* scene_ = nullptr;
  vtkWeakPointer<vtkVolume> keyedVolume_;  // the volume whose keys hold this pass
  vtkSmartPointer<vtkRenderPass> delegate_;
  vtkSmartPointer<vtkCamera> lightCamera_;
  vtkSmartPointer<vtkOpenGLFramebufferObject> map_;
  vtkSmartPointer<vtkTextureObject> dummy_;  // bound while no map is (a sampler must name a 2D texture)
  int mapSize_ = 0, lastMapSize_ = 0;
  bool mapReady_ = false;
  double depthRangeMm_ = 1.0, mapMmPerTexel_ = 1.0;
  std::array<float, 16> viewToShadow_{};  // column-major, for glUniformMatrix4fv
};

}  // namespace fivrs
