// FIVRS ray caster: the ray itself (setup, the sample loops per mode, DVR compositing). Inserted
// right after volume_dec.glsl, whose helpers it uses.

// Ray setup: matrices, and the ray clipped to the crop box (samples stay on VTK's step grid).
// Returns false when the ray misses the box.
bool fv_begin() {
  fv_dims = vec3(textureSize(in_volume[0], 0));
  fv_cell = 1.0 / fv_dims;
  fv_texToView = in_modelViewMatrix * in_volumeMatrix[0] * in_textureDatasetMatrix[0] *
                 inverse(in_cellToPoint[0]);
  fv_viewToTex = in_cellToPoint[0] * in_inverseTextureDatasetMatrix[0] *
                 in_inverseVolumeMatrix[0] * in_inverseModelViewMatrix;
  fv_normalMatrix = transpose(mat3(fv_viewToTex));
  fv_rayView = normalize((fv_texToView * vec4(g_dirStep, 0.0)).xyz);
  vec3 d = g_dirStep;
  d = mix(d, vec3(1e-12), lessThan(abs(d), vec3(1e-12)));
  vec3 t0 = (fv_cropMin - g_dataPos) / d, t1 = (fv_cropMax - g_dataPos) / d;
  vec3 tn = min(t0, t1), tf = max(t0, t1);
  float tEnter = max(max(tn.x, tn.y), tn.z);
  float tExit = min(min(tf.x, tf.y), tf.z);
  if (tExit < max(tEnter, 0.0)) return false;
  int axis = tn.x >= tn.y && tn.x >= tn.z ? 0 : (tn.y >= tn.z ? 1 : 2);
  fv_entryNormal = vec3(0.0);
  fv_entryNormal[axis] = -sign(g_dirStep[axis]);
  fv_entryInside = tEnter <= 0.0;
  fv_entryPos = g_dataPos + max(tEnter, 0.0) * g_dirStep;
  float skip = max(ceil(tEnter), 0.0);
  g_dataPos += skip * g_dirStep;
  g_currentT += skip;
  g_terminatePointMax = min(g_terminatePointMax, floor(tExit));
  return g_currentT <= g_terminatePointMax;
}

// The sample loops below are kept tiny on purpose: a software rasteriser (llvmpipe) runs every
// instruction of a loop body for every step, masked or not, so shading happens outside them.

// All visible segments opaque, no CT: march to the first sample inside the field, then refine.
void fv_marchFirstHit(vec3 p, vec3 d, int steps) {
  if (texture3D(in_volume[0], p).r > fv_iso) {
    fv_surface(fv_entryPos, -1, true);
    return;
  }
  bool hit = false;
  for (int i = 1; i < steps; ++i) {
    p += d;
    if (texture3D(in_volume[0], p).r > fv_iso) {
      hit = true;
      break;
    }
  }
  if (hit) fv_surface(fv_bisect(p - d, p, -1), -1, false);
}

// The general label march: optionally through the CT overlay, optionally label by label
// (hidden or translucent segments). Each surface entered is shaded and composited in turn.
void fv_marchLabels(vec3 p, vec3 d, int steps, const bool ct, const bool perLabel) {
  float ctScale = in_sampleDistance / fv_ctUnit;
  int i = 0;
  int current = 0;  // label the ray is inside (0: outside anything visible)
  bool first = true;
  while (i < steps && g_fragColor.a < 0.996) {
    int entered = -1;
    for (; i < steps; ++i) {
      vec4 s = texture3D(in_volume[0], p);
      if (ct) {
        vec4 c = fv_ct(s.a);
        float a = c.a * fv_ctOverlay;
        if (a > 0.0) fv_composite(c.rgb, 1.0 - pow(1.0 - min(a, 0.999), ctScale));
      }
      int inside = 0;
      if (perLabel) {
        // A label's own field never exceeds the packed one: only look closer where that is in.
        if (s.r > fv_iso) {
          float fl;
          int l = fv_dominant(p, fl);
          inside = l > 0 && fl > fv_iso ? l : 0;
        }
      } else {
        inside = s.r > fv_iso ? 1 : 0;
      }
      if (inside != 0 && inside != current) {
        entered = inside;
        current = inside;
        break;
      }
      current = inside;
      first = false;
      p += d;
    }
    if (entered < 0) break;
    int sel = perLabel ? entered : -1;
    fv_surface(first ? fv_entryPos : fv_bisect(p - d, p, sel), sel, first);
    first = false;
    p += d;
    ++i;
  }
}

vec4 fv_dvrSample(vec3 p, float lengthMm, out vec3 litA, out vec3 litB) {
  vec4 s = texture3D(in_volume[0], p);
  vec4 tf = fv_ct(s.a);
  float a = tf.a * smoothstep(0.35, 0.65, s.r);
  litA = vec3(0.0);
  litB = vec3(0.0);
  if (a <= 0.002) return vec4(0.0);
  a = 1.0 - pow(1.0 - min(a, 0.999), lengthMm / fv_ctUnit);
  // Normal of the CT as the drill left it: the gradient of image x occupancy, over a stencil
  // that widens with the smoothing N (a smoothed gradient, at no extra fetches).
  vec3 g;
  float reach = max(1.0, 0.5 * float(fv_smoothN));
  for (int ax = 0; ax < 3; ++ax) {
    vec3 e = vec3(0.0);
    e[ax] = fv_cell[ax] * reach;
    vec4 p1 = texture3D(in_volume[0], p + e), p0 = texture3D(in_volume[0], p - e);
    g[ax] = p1.a * smoothstep(0.35, 0.65, p1.r) - p0.a * smoothstep(0.35, 0.65, p0.r);
  }
  vec3 n = length(g) > 1e-4 ? normalize(fv_normalMatrix * -(g / fv_cell)) : -fv_rayView;
  fv_shadeSplit(tf.rgb, n, -fv_rayView, litA, litB);
  return vec4(-g, a);
}

// Direct volume rendering of the CT, faded out where the drill removed material. One shadow ray
// per pixel, from where the ray becomes half opaque (the surface a viewer sees).
void fv_marchDvr(vec3 p, vec3 d, int steps) {
  vec3 accA = vec3(0.0), accB = vec3(0.0);
  float alpha = 0.0;
  bool split = false;       // past the half-opaque point: contributions wait for the shadow
  vec3 shadowAt = p, shadowNormal = vec3(0.0);
  for (int i = 0; i < steps && alpha < 0.996; ++i) {
    vec3 la, lb;
    vec4 g = fv_dvrSample(p, in_sampleDistance, la, lb);
    if (g.w > 0.1 && alpha < 0.5) {
      // A sharp surface not yet seen through: integrate this step in eighths, against the
      // wood-grain rings a fixed step grid leaves on such surfaces.
      vec4 sum = vec4(0.0);
      vec3 sa = vec3(0.0), sb = vec3(0.0);
      for (int q = 0; q < 8; ++q) {
        vec3 qa, qb;
        vec4 gq = fv_dvrSample(p - d * (0.875 - 0.125 * float(q)), 0.125 * in_sampleDistance, qa, qb);
        float w = (1.0 - sum.w) * gq.w;
        sa += w * qa;
        sb += w * qb;
        sum.w += w;
      }
      g.w = sum.w;
      la = sum.w > 0.0 ? sa / sum.w : la;
      lb = sum.w > 0.0 ? sb / sum.w : lb;
    }
    if (g.w > 0.0) {
      float w = (1.0 - alpha) * g.w;
      if (!split && alpha + w > 0.5) {
        // Where, within this step, the ray became half opaque: a fixed sample position would
        // start shadow rays at depths that jump by a step (rings on flat surfaces).
        split = true;
        shadowAt = p - d + d * clamp((0.5 - alpha) / w, 0.0, 1.0);
        shadowNormal = g.xyz;
      }
      if (split) {
        accA += w * la;
        accB += w * lb;
      } else {
        accA += w * (la + lb);
      }
      alpha += w;
    }
    p += d;
  }
  if (fv_output != 0) {
    // Flat outputs of DVR (the shadow map's depth): where the ray became half opaque.
    g_fragColor = vec4(0.0);
    if (split) fv_flatOutput(shadowAt, -1, false);
    return;
  }
  float shadow = 1.0;
  if (split && fv_shadows == 1) {
    vec3 outward = shadowNormal * fv_cell;
    outward = length(outward) > 0.0 ? normalize(outward) : vec3(0.0);
    shadow = fv_keyShadow(shadowAt, outward, (fv_texToView * vec4(shadowAt, 1.0)).xyz);
  }
  g_fragColor = vec4(accA + accB * shadow, alpha);
}

// The whole ray, run in place of VTK's sample loop (which is then skipped).
void fv_castRay() {
  if (fv_begin()) {
    int steps = int(g_terminatePointMax - g_currentT) + 1;
    vec3 p = g_dataPos, d = g_dirStep;
    if (fv_mode == 2) {
      fv_marchDvr(p, d, steps);
    } else if (fv_mode == 1 && fv_output == 0) {
      if (fv_complex == 1) fv_marchLabels(p, d, steps, true, true);
      else fv_marchLabels(p, d, steps, true, false);
    } else {
      if (fv_complex == 1) fv_marchLabels(p, d, steps, false, true);
      else fv_marchFirstHit(p, d, steps);
    }
  }
  g_exit = true;
}
