// FIVRS iso-surface / DVR ray caster: declarations and functions. Inserted after VTK 9.1's own
// declarations (at the picking declarations tag), so VTK's in_volume, g_dataPos, g_dirStep,
// g_fragColor and matrices are in scope. Uniforms fv_* are declared by VTK from the custom uniforms that
// vtk_ext/IsoSurfaceShader.cpp sets.
//
// The volume is RGBA8 (vtk_ext/SurfaceFieldBuilder.h): r = surface field (iso 0.5), g = the field
// blurred for the fast normals, b = label value, a = image (CT) packed into 8 bits.
// Texture coordinates are VTK's point-adjusted ones: texel centres at (i + 0.5) / dims.

const float fv_iso = 127.5 / 255.0;
const int fv_bisections = 6;     // 1/64 of a ray step: well below a voxel
const int fv_shadowSteps = 96;   // one voxel each

vec3 fv_dims;          // texels per axis
vec3 fv_cell;          // one texel in texture coordinates
mat4 fv_texToView;     // texture coordinates -> eye coordinates
mat4 fv_viewToTex;
mat3 fv_normalMatrix;  // texture-space gradients -> eye-space normals (inverse transpose)
vec3 fv_rayView;       // the ray's direction in eye coordinates
vec3 fv_entryPos;      // where the ray enters the crop box
vec3 fv_entryNormal;   // outward normal of the face it enters through (texture space)
bool fv_entryInside;   // the ray starts inside the box (camera inside the volume)

vec4 fv_texel(ivec3 c) {
  return texelFetch(in_volume[0], clamp(c, ivec3(0), ivec3(fv_dims) - 1), 0);
}

int fv_labelOf(vec4 t) { return int(t.b * 255.0 + 0.5); }

bool fv_visible(int label) { return fv_labelColor[label].a > 0.002; }

bool fv_inCrop(vec3 p) {
  return all(greaterThanEqual(p, fv_cropMin)) && all(lessThanEqual(p, fv_cropMax));
}

// The trilinear weights and lower texel of p; corner n is lower + (n&1, n>>1&1, n>>2&1).
ivec3 fv_corners(vec3 p, out vec3 f) {
  vec3 q = p * fv_dims - 0.5;
  vec3 b = floor(q);
  f = q - b;
  return ivec3(b);
}

float fv_weight(vec3 f, int n) {
  vec3 o = vec3(float(n & 1), float((n >> 1) & 1), float((n >> 2) & 1));
  vec3 w = mix(1.0 - f, f, o);
  return w.x * w.y * w.z;
}

ivec3 fv_offset(int n) { return ivec3(n & 1, (n >> 1) & 1, (n >> 2) & 1); }

// The field restricted to one label (label >= 0) or to visible labels (label < 0), interpolated by
// hand: hardware filtering would blend hidden segments into the surface.
float fv_maskedField(vec3 p, int label) {
  vec3 f;
  ivec3 c = fv_corners(p, f);
  float sum = 0.0;
  for (int n = 0; n < 8; ++n) {
    vec4 t = fv_texel(c + fv_offset(n));
    int l = fv_labelOf(t);
    float keep = label < 0 ? float(fv_visible(l)) : float(l == label);
    sum += fv_weight(f, n) * t.r * keep;
  }
  return sum;
}

// sel < 0: the packed field (all segments, hardware filtered); sel >= 0: that label only.
float fv_eval(vec3 p, int sel) {
  return sel < 0 ? texture3D(in_volume[0], p).r : fv_maskedField(p, sel);
}

// The visible label that contributes most around p, and the field of that label there.
int fv_dominant(vec3 p, out float fieldOfLabel) {
  vec3 f;
  ivec3 c = fv_corners(p, f);
  int labels[8];
  float contrib[8];
  int best = 0;
  float bestValue = 0.0;
  for (int n = 0; n < 8; ++n) {
    vec4 t = fv_texel(c + fv_offset(n));
    labels[n] = fv_labelOf(t);
    contrib[n] = fv_weight(f, n) * t.r;
    if (fv_visible(labels[n]) && contrib[n] > bestValue) {
      bestValue = contrib[n];
      best = labels[n];
    }
  }
  fieldOfLabel = 0.0;
  for (int n = 0; n < 8; ++n) fieldOfLabel += labels[n] == best ? contrib[n] : 0.0;
  return best;
}

// Between a (outside) and b (inside): the surface crossing, refined by bisection.
vec3 fv_bisect(vec3 a, vec3 b, int sel) {
  for (int i = 0; i < fv_bisections; ++i) {
    vec3 m = 0.5 * (a + b);
    if (fv_eval(m, sel) > fv_iso) b = m;
    else a = m;
  }
  return 0.5 * (a + b);
}

// Central-difference gradient in texture coordinates (points into the anatomy).
vec3 fv_centralDiff(vec3 p, int sel, bool smoothed) {
  vec3 g;
  for (int a = 0; a < 3; ++a) {
    vec3 e = vec3(0.0);
    e[a] = fv_cell[a];
    if (smoothed) g[a] = texture3D(in_volume[0], p + e).g - texture3D(in_volume[0], p - e).g;
    else g[a] = fv_eval(p + e, sel) - fv_eval(p - e, sel);
    g[a] /= 2.0 * fv_cell[a];
  }
  return g;
}

// FIVRS's normal: the mean of N^3 central-difference gradients on a voxel-spaced grid around p.
vec3 fv_fivrsGradient(vec3 p, int sel, int n) {
  vec3 sum = vec3(0.0);
  float h = 0.5 * float(n - 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        sum += fv_centralDiff(p + (vec3(float(i), float(j), float(k)) - h) * fv_cell, sel, false);
  return sum / float(n * n * n);
}

// Whether the surface at p separates `label` from empty space only (no other label near), so the
// pre-blurred field of all segments gives its normal.
bool fv_outerSurface(vec3 p, int label) {
  vec3 f;
  ivec3 c = fv_corners(p, f);
  for (int n = 0; n < 8; ++n) {
    int l = fv_labelOf(fv_texel(c + fv_offset(n)));
    if (l != 0 && l != label) return false;
  }
  return true;
}

vec3 fv_gradient(vec3 p, int sel) {
  if (fv_smoothN <= 1) return fv_centralDiff(p, sel, false);
  if (fv_smoothMethod == 1 && (sel < 0 || fv_outerSurface(p, sel))) return fv_centralDiff(p, -1, true);
  return fv_fivrsGradient(p, sel, fv_smoothN);
}

// Colour of the surface at p: the labels of the 8 texels around it weighted by their share of the
// field, so boundaries between segments are smooth rather than voxel steps.
vec4 fv_surfaceColor(vec3 p, int sel) {
  if (sel >= 0) return fv_labelColor[sel];
  vec3 f;
  ivec3 c = fv_corners(p, f);
  vec3 rgb = vec3(0.0);
  float total = 0.0;
  for (int n = 0; n < 8; ++n) {
    vec4 t = fv_texel(c + fv_offset(n));
    float w = fv_weight(f, n) * t.r;
    rgb += w * fv_labelColor[fv_labelOf(t)].rgb;
    total += w;
  }
  return vec4(total > 0.0 ? rgb / total : fv_labelColor[fv_labelOf(fv_texel(ivec3(p * fv_dims)))].rgb, 1.0);
}

vec4 fv_ct(float x) {
  float t = clamp(x, 0.0, 1.0) * 255.0;
  int i = int(floor(t));
  int j = min(i + 1, 255);
  return mix(fv_ctTable[i], fv_ctTable[j], t - float(i));
}

// Opacity of one DVR sample over `lengthMm` of ray.
float fv_dvrAlpha(vec4 s, float lengthMm) {
  float a = fv_ct(s.a).a * smoothstep(0.35, 0.65, s.r);
  return a <= 0.0 ? 0.0 : 1.0 - pow(1.0 - min(a, 0.999), lengthMm / fv_ctUnit);
}

// One texture-space step of `voxels` voxels along the eye-space direction dirView.
vec3 fv_texStep(vec3 dirView, float voxels) {
  vec3 d = mat3(fv_viewToTex) * dirView;
  return d / max(length(d * fv_dims), 1e-6) * voxels;
}

// Soft self-shadow: transmittance along a ray towards the light. The iso band widens with the
// distance travelled, so far occluders cast wider, softer penumbrae (what PCF gives a shadow map).
float fv_selfShadow(vec3 p, vec3 outward) {
  vec3 stepTex = fv_texStep(fv_lightDir, 1.0);
  vec3 q = p + outward * fv_cell * 1.5 + stepTex;
  float stepMm = length((fv_texToView * vec4(stepTex, 0.0)).xyz);
  float t = 1.0;
  for (int i = 0; i < fv_shadowSteps; ++i) {
    if (!fv_inCrop(q)) break;
    if (fv_mode == 2) {
      t *= 1.0 - fv_dvrAlpha(texture3D(in_volume[0], q), stepMm);
    } else {
      float f = fv_complex == 1 ? fv_maskedField(q, -1) : texture3D(in_volume[0], q).r;
      // Capped below the iso value so that empty space (f = 0) never dims.
      float w = min(0.04 + fv_shadowSoftness * (0.05 + 0.012 * float(i)), 0.45);
      t *= 1.0 - smoothstep(fv_iso - w, fv_iso + w, f);
    }
    if (t < 0.02) return 0.0;
    q += stepTex;
  }
  return t;
}

// The drill (burr sphere at the tip, shaft cylinder to the handle) as an analytic occluder, so
// it shadows the anatomy it works in without being part of the volume.
float fv_toolShadow(vec3 pView) {
  if (fv_tool == 0) return 1.0;
  vec3 p = (in_inverseModelViewMatrix * vec4(pView, 1.0)).xyz;
  vec3 u = normalize((in_inverseModelViewMatrix * vec4(fv_lightDir, 0.0)).xyz);
  vec3 a = fv_toolTip, v = fv_toolTop - fv_toolTip;
  float sb = max(dot(a - p, u), 0.0);
  float db = length(p + sb * u - a) - fv_toolRadii.x;
  // Closest approach of the light ray to the shaft segment: alternate the two projections.
  float s = sb, t = 0.0;
  for (int i = 0; i < 3; ++i) {
    t = clamp(dot(p + s * u - a, v) / max(dot(v, v), 1e-9), 0.0, 1.0);
    s = max(dot(a + t * v - p, u), 0.0);
  }
  float ds = length(p + s * u - (a + t * v)) - fv_toolRadii.y;
  float penB = 0.05 + fv_shadowSoftness * 0.06 * sb;
  float penS = 0.05 + fv_shadowSoftness * 0.06 * s;
  return min(smoothstep(-penB, penB, db), smoothstep(-penS, penS, ds));
}

#ifdef FV_SHADOW_MAP
// The shadow map of vtk_ext/ShadowMapPass (which defines FV_SHADOW_MAP and these uniforms): the
// first surface's distance from the key light, 24 bits in r, g, b (1 = nothing in the way).
// The nearer of the volume's surface and an opaque prop (the drill, in the depth buffer).
float fv_mapDepth(vec2 uv) {
  vec3 c = floor(texture(fv_shadowMap, uv).rgb * 255.0 + 0.5);
  float volume = dot(c, vec3(65536.0, 256.0, 1.0)) / 16777215.0;
  float prop = fv_shadowDepthRange.x + texture(fv_shadowDepth, uv).r * fv_shadowDepthRange.y;
  return min(volume, prop);
}

// Percentage-closer filtering: the share of 5x5 map texels around the point's place in the map
// that do not hold a surface nearer to the light than the point (less a bias).
float fv_mapShadow(vec3 pView) {
  vec4 s = fv_viewToShadow * vec4(pView, 1.0);
  if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 1.0;
  float depth = s.z - fv_shadowMapParams.z;
  vec2 step = vec2(fv_shadowMapParams.x * fv_shadowMapParams.y);
  float lit = 0.0;
  for (int j = -2; j <= 2; ++j)
    for (int i = -2; i <= 2; ++i) lit += depth <= fv_mapDepth(s.xy + vec2(float(i), float(j)) * step) ? 1.0 : 0.0;
  return lit / 25.0;
}
#endif

// The key light's shadow at a surface point: the shadow map where the pass made one (the drill
// is in it), else a ray towards the light through the volume times the drill's analytic shadow.
float fv_keyShadow(vec3 hit, vec3 outward, vec3 pView) {
#ifdef FV_SHADOW_MAP
  if (fv_shadowMapOn == 1) return fv_mapShadow(pView);
#endif
  return fv_selfShadow(hit, outward) * fv_toolShadow(pView);
}

// Phong with a key light (the shadow caster) and a weak headlight fill, a studio matcap
// looked up by the eye-space normal (procedural: a clay sphere lit by the same key light), or the
// lightmap: the room's irradiance by the patient-space normal, plus the key light.
// Split as a + b * shadow: lighting is affine in the key light's shadow factor, which lets the
// DVR loop apply one shadow ray per pixel after it.
// The lightmap's irradiance (vtk_ext/Lightmap.h) for a unit LPS normal.
vec3 fv_lightmap(vec3 n) {
  float p[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, 3.0 * n.z * n.z - 1.0, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 e = vec3(0.0);
  for (int k = 0; k < 9; ++k) e += fv_lightmapSh[k] * p[k];
  return max(e, vec3(0.0));
}

void fv_shadeSplit(vec3 albedo, vec3 n, vec3 v, out vec3 a, out vec3 b) {
  if (dot(n, v) < 0.0) n = -n;
  vec3 l = normalize(fv_lightDir);
  float nl = max(dot(n, l), 0.0);
  if (fv_lighting == 2) {
    // The room, fixed to the patient (eye normal back to LPS), plus the key light and a gloss.
    vec3 world = normalize(mat3(in_inverseModelViewMatrix) * n);
    vec3 h = normalize(l + v);
    float spec = nl > 0.0 ? pow(max(dot(n, h), 0.0), fv_material.w) : 0.0;
    a = albedo * 0.85 * fv_lightmap(world);
    b = albedo * 0.45 * nl + 0.5 * fv_material.z * spec;
  } else if (fv_lighting == 1) {
    float fill = 0.5 + 0.5 * n.y;
    float rim = pow(1.0 - max(n.z, 0.0), 3.0);
    float gloss = pow(max(dot(n, normalize(l + vec3(0.0, 0.0, 1.0))), 0.0), 28.0);
    a = albedo * (0.18 + 0.20 * fill + 0.25 * rim);
    b = albedo * 0.62 * nl + vec3(0.30) * gloss;
  } else {
    vec3 h = normalize(l + v);
    float spec = nl > 0.0 ? pow(max(dot(n, h), 0.0), fv_material.w) : 0.0;
    a = albedo * (fv_material.x + 0.14 * max(dot(n, v), 0.0));
    b = albedo * fv_material.y * nl + fv_material.z * spec;
  }
}

// v: unit vector from the surface towards the eye.
vec3 fv_shade(vec3 albedo, vec3 n, vec3 v, float shadow) {
  vec3 a, b;
  fv_shadeSplit(albedo, n, v, a, b);
  return a + b * shadow;
}

void fv_composite(vec3 rgb, float a) {
  g_fragColor.rgb += (1.0 - g_fragColor.a) * a * rgb;
  g_fragColor.a += (1.0 - g_fragColor.a) * a;
}

// Recording cameras (fv_output 1, 2): the first surface's segment colour, unlit, so every pixel
// carries its label's exact colour (a segmentation image); or its depth along the view axis in
// mm, as a 24-bit fraction of fv_depthRange in r, g, b (vtk_ext/RecordingCameras decodes it).
// Either ends the ray.
void fv_flatOutput(vec3 hit, int sel, bool cap) {
  if (fv_output == 1) {
    float fl;
    int l = sel >= 0 ? sel : fv_dominant(hit, fl);
    if (l <= 0) l = fv_labelOf(fv_texel(ivec3(hit * fv_dims)));
    g_fragColor = vec4(fv_labelColor[l].rgb, 1.0);
    return;
  }
  vec3 pView = (fv_texToView * vec4(hit, 1.0)).xyz;
  float v = floor(clamp(-pView.z / fv_depthRange, 0.0, 1.0) * 16777215.0 + 0.5);
  float r = floor(v / 65536.0);
  v -= r * 65536.0;
  float g = floor(v / 256.0);
  g_fragColor = vec4(r, g, v - g * 256.0, 255.0) / 255.0;
}

// Shades and composites the surface found at `hit` (sel as in fv_eval; cap: the crop or volume
// face the ray entered through).
void fv_surface(vec3 hit, int sel, bool cap) {
  if (fv_output != 0) {
    fv_flatOutput(hit, sel, cap);
    return;
  }
  vec3 grad = cap ? -fv_entryNormal : fv_gradient(hit, sel);
  vec3 nView = normalize(fv_normalMatrix * -grad);
  if (cap && fv_entryInside) nView = vec3(0.0, 0.0, 1.0);
  vec3 pView = (fv_texToView * vec4(hit, 1.0)).xyz;
  vec4 c = fv_surfaceColor(hit, sel);
  float shadow = 1.0;
  if (fv_shadows == 1) {
    vec3 outward = -grad * fv_cell;
    outward = length(outward) > 0.0 ? normalize(outward) : vec3(0.0);
    shadow = fv_keyShadow(hit, outward, pView);
  }
  fv_composite(fv_shade(c.rgb, nView, normalize(-pView), shadow), c.a);
}
