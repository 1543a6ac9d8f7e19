//VTK::System::Dec
//VTK::Output::Dec
// HMD lens pre-distortion for one eye (vtk_ext/HmdDistortionPass draws it once per eye over that
// eye's panel viewport). For every panel pixel: where the lens will make it appear, sample the
// undistorted eye image there (inverse radial distortion about the lens centre), each colour
// channel at its own radius (chromatic aberration correction), black outside the eye image.
// vtk_ext/LensDistortion.cpp is the CPU twin of this arithmetic; HeadsetProfile.h the model.

in vec2 texCoord;          // panel position, 0..1 (x right, y up)
uniform sampler2D source;  // the eye image
uniform vec2 panelMm;      // the eye's panel size, mm
uniform vec2 lensCenterMm; // centre of distortion on the panel, mm from its lower left
uniform float warpRadiusMm;
uniform vec4 coeffs;       // k1, k2, k3, scale
uniform int model;         // 0: FIVRS (scale + k3 r + k2 r^2 + k1 r^3), 1: even polynomial
uniform vec3 chroma;       // radial scale of the red, green and blue samples

float radialFactor(float rho) {
  if (model == 0) return coeffs.w + rho * (coeffs.z + rho * (coeffs.y + rho * coeffs.x));
  float r2 = rho * rho;
  return coeffs.w * (1.0 + r2 * (coeffs.x + r2 * (coeffs.y + r2 * coeffs.z)));
}

float sampleChannel(vec2 displacedMm, float aberration, int c) {
  vec2 tc = (lensCenterMm + aberration * displacedMm) / panelMm;
  if (any(lessThan(tc, vec2(0.0))) || any(greaterThan(tc, vec2(1.0)))) return 0.0;
  return texture(source, tc)[c];
}

void main() {
  vec2 r = (texCoord * panelMm - lensCenterMm) / warpRadiusMm;
  vec2 displacedMm = r * radialFactor(length(r)) * warpRadiusMm;
  gl_FragData[0] = vec4(sampleChannel(displacedMm, chroma.r, 0),
                        sampleChannel(displacedMm, chroma.g, 1),
                        sampleChannel(displacedMm, chroma.b, 2), 1.0);
}
