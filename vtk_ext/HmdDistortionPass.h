#pragma once
// The HMD output as a VTK render pass (vtkRenderer::SetPass): renders the renderer's props once
// per eye (StereoRig's off-axis eye cameras) into an eye framebuffer, then draws both eye images
// side by side into the renderer's area, pre-distorted for the headset's lenses
// (resources/shaders/hmd_distortion.glsl, LensDistortion.h) with black around them.
//
// Each eye image gets the aspect ratio of the profile's panel: the largest such rectangle in each
// half of the area (the whole half in a 2 * eye_width x eye_height fullscreen window), rendered at
// that size times render_scale. While rendering an eye, the renderer's viewport is shrunk to the
// eye image's size at the window's origin, so everything VTK derives from the renderer's size
// (2D actors, the GPU ray caster's depth copy and window size) matches the eye framebuffer.
//
// Failures (an invalid profile, no framebuffer, shader errors, an area too small for two eyes) fall
// back to the plain mono view, report once through vtkErrorMacro (an ErrorEvent observer can take
// it) and stay in lastError() until a frame succeeds again.
#include <memory>
#include <string>

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkRenderPass.h>

#include "render/HeadsetProfile.h"

class vtkCamera;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderStepsPass;

namespace fivrs {

class HmdDistortionPass : public vtkRenderPass {
 public:
  static HmdDistortionPass* New();
  vtkTypeMacro(HmdDistortionPass, vtkRenderPass)  // no semicolon: the macro ends with one (-Wpedantic)

  void setProfile(const HeadsetProfile& profile);
  const HeadsetProfile& profile() const { return profile_; }
  // Off: the same two eye views drawn straight into the window halves, no eye framebuffers and
  // no lens warp (plain side-by-side stereo: 3D monitors, checking the eye images, and the
  // benchmark's peer). render_scale does not apply then. On by default.
  void setLensCorrection(bool on);
  bool lensCorrection() const { return lensCorrection_; }

  // Where the eyes go in an area of width x height pixels (from its lower left).
  struct Layout {
    bool valid = false;
    int eyeX[2] = {0, 0}, eyeY = 0;  // lower left of each eye's panel viewport
    int eyeWidth = 0, eyeHeight = 0;
    int textureWidth = 0, textureHeight = 0;  // the eye images' render size
  };
  static Layout layout(const HeadsetProfile& profile, int width, int height);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  // Empty while frames succeed; otherwise why the last frame fell back to the mono view.
  const std::string& lastError() const { return lastError_; }
  // The eye cameras of the last frame (0 left, 1 right).
  vtkCamera* eyeCamera(int eye) const;
  // The OpenGL framebuffer holding eye `eye`'s image of the last frame before the lens warp, and
  // its size; 0 when the last frame had none (lens correction off, a fallback to mono). For the
  // instructor's mirror, read while the frame's context is current.
  unsigned int eyeFramebuffer(int eye, int* width, int* height) const;

  // What renders each eye image (null: VTK's own steps).
  void setDelegate(vtkRenderPass* delegate);

 protected:
  HmdDistortionPass();
  ~HmdDistortionPass() override;

 private:
  HmdDistortionPass(const HmdDistortionPass&) = delete;
  void operator=(const HmdDistortionPass&) = delete;

  bool ensureTargets(vtkOpenGLRenderWindow* window, int width, int height);
  bool ensureShader(vtkOpenGLRenderWindow* window);
  bool renderEyes(const vtkRenderState* s, const Layout& l);
  void renderSideBySide(const vtkRenderState* s, const Layout& l, const int area[4]);
  void clearArea(vtkOpenGLRenderWindow* window, const int area[4]);
  void composite(vtkOpenGLRenderWindow* window, const Layout& l, const int area[4]);
  void renderPlain(const vtkRenderState* s);
  void fail(const std::string& why);
  void releaseTargets(vtkWindow* w);

  HeadsetProfile profile_;
  // Renders each eye: camera, lights, opaque, translucent, volumes, overlay (vtkRenderStepsPass
  // unless setDelegate gave another, e.g. the scene's ShadowMapPass).
  vtkSmartPointer<vtkRenderPass> delegate_;
  vtkNew<vtkCamera> eyeCameras_[2];
  vtkSmartPointer<vtkOpenGLFramebufferObject> targets_[2];
  int targetSize_[2] = {0, 0};
  std::unique_ptr<vtkOpenGLQuadHelper> quad_;
  std::string lastError_;
  std::string profileError_;  // HeadsetProfile::validate() of the profile set
  bool lensCorrection_ = true;
};

}  // namespace fivrs
