#version 460
// Ray marches the clouds of a cluster (boxes that interpenetrate) together:
// at each sample every cloud's density adds its extinction and its scattered
// light, so the nearer density is in front sample by sample, which drawing
// the boxes one over another cannot give. The sources mix as
// S = sum_i sigma_i S_i over sigma = sum_i sigma_i, integrated over each step as
// S (1 - T) / sigma, the single-cloud march's rule (cloud_march.frag.glsl) for
// several media. No empty-space skipping: clusters are few.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(set = 0, binding = 0) uniform View { CloudViewUniforms view; };
layout(set = 0, binding = 1) uniform sampler2D sceneDepth;
layout(set = 0, binding = 2) uniform Cluster { ClusterUniforms cluster; };
// One binding a cloud, indexed only by literals (CLOUD below): arrays of
// samplers indexed by a loop counter would need a device feature.
layout(set = 0, binding = 3) uniform sampler3D pairs0;
layout(set = 0, binding = 4) uniform sampler3D pairs1;
layout(set = 0, binding = 5) uniform sampler3D pairs2;
layout(set = 0, binding = 6) uniform sampler3D pairs3;
layout(set = 0, binding = 7) uniform sampler3D light0;
layout(set = 0, binding = 8) uniform sampler3D light1;
layout(set = 0, binding = 9) uniform sampler3D light2;
layout(set = 0, binding = 10) uniform sampler3D light3;
// The orders model's sky orders (cloud_march.frag.glsl's skyOrders; the light volume in the other models).
layout(set = 0, binding = 11) uniform sampler3D sky0;
layout(set = 0, binding = 12) uniform sampler3D sky1;
layout(set = 0, binding = 13) uniform sampler3D sky2;
layout(set = 0, binding = 14) uniform sampler3D sky3;
// The clouds drawn: 2 to kMaxClusterClouds (unused bindings hold cloud 0's images).
layout(constant_id = 0) const uint kClouds = 2u;
// The most multiple-scattering octaves of the cluster's clouds; each cloud weighs the octaves past its own count by 0.
// (A loop bound read from the uniform block made lavapipe leak host memory every frame.)
layout(constant_id = 1) const uint kOctaves = 3u;
#include "cloud_view.glsl"
#include "cloud_optics.glsl"
#include "cloud_sun_step.glsl"

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outDepth;  // kCloudDepthUnit, premultiplied; alpha: the transmittance again

// Cloud i's extinction (m^-1) and scattered radiance per unit extinction at `position`, in the cloud's model
// (as cloud_march.frag.glsl has them; the octaves' factors from the uniform block).
// `logLight`: log2 of the sun's light there (sunLogLight in the escape models); `skyOrders`: the orders model's X_sky.
vec4 cloudSource(ClusterCloud c, float density, vec4 lightTexel, float logLight, float skyOrders, float cosTheta, vec3 sunLight,
                 vec3 ambient, float height) {
  bool escape = c.model.x != 0.0;
  float visibility = lightTexel.b, escaping = escape ? 1.0 - powerOfShare(visibility, c.model.y) : 1.0;
  float sunShare = 0.0;
  for (uint octave = 0u; octave < kOctaves; ++octave) {
    uint v = octave / 4u, k = octave % 4u;
    float lobes = phase(cosTheta, vec4(c.phase.xy * c.octaveAsymmetry[v][k], c.phase.z, 0.0));
    sunShare += (octave == 0u ? 1.0 : escaping) * c.octaveWeight[v][k] * lobes * exp2(c.octaveExponent[v][k] * logLight);
  }
  sunShare += c.phase.w * lightTexel.r;  // the orders model's scattering orders (0 in the other models)
  float skyShare = !escape ? mix(0.35, 1.0, height) : c.model.w != 0.0 ? visibility + skyOrders : escapeSkyLight(visibility, c.model.z);
  vec3 scattered = c.optics.y * (sunLight * sunShare + ambient * c.optics.z * skyShare);
  return vec4(scattered, c.optics.x * density);
}

void main() {
  vec2 pixel = marchPixel();
  if (any(greaterThanEqual(pixel, vec2(cluster.march.zw)))) discard;  // a sparse target's last row or column
  vec2 uv = (pixel + 0.5) / vec2(cluster.march.zw);
  vec3 origin = view.cameraPosition.xyz;
  vec3 direction = viewRay(uv);
  // The march covers every box the ray meets, at the finest of their steps.
  float start = 1.0 / 0.0, end = 0.0, stepLength = 1.0 / 0.0;
  for (uint i = 0u; i < kClouds; ++i) {
    ClusterCloud c = cluster.clouds[i];
    vec2 hit = intersectBox(origin, direction, c.boxMin.xyz, c.boxMin.xyz + c.boxSize.xyz);
    if (hit.y <= max(hit.x, 0.0)) continue;
    start = min(start, max(hit.x, 0.0));
    end = max(end, hit.y);
    stepLength = min(stepLength, marchStepLength(direction, c.cells.xyz, cluster.params.y));
  }
  end = min(end, forwardDistance(texture(sceneDepth, uv).r) / dot(direction, view.cameraForward.xyz));
  if (end <= start) discard;

  float jitter = cluster.params.z * interleavedGradientNoise(pixel + 0.5, cluster.march.y);
  vec3 sunLight = view.sunRadiance.rgb * kPi;
  float cosTheta = dot(direction, view.sunDirection.xyz);
  vec3 ambient = view.ambientRadiance.rgb;
  vec4 sunSteps[kMaxClusterClouds];
#define SUN_STEP(k) \
  if (k < kClouds) sunSteps[k] = sunStepOf(view.sunDirection.xyz, cluster.clouds[k].boxSize.xyz, vec3(textureSize(light##k, 0)), vec3(textureSize(pairs##k, 0)), cluster.clouds[k].optics.x);
  SUN_STEP(0)
  SUN_STEP(1)
  SUN_STEP(2)
  SUN_STEP(3)
#undef SUN_STEP
  vec3 radiance = vec3(0.0);
  float transmittance = 1.0, depthSum = 0.0;
  for (uint i = 0u; i < cluster.march.x; ++i) {
    float t = start + (float(i) + jitter) * stepLength;
    if (t >= end || transmittance < cluster.params.x) break;
    vec3 position = origin + t * direction;
    float sigma = 0.0;
    vec3 source = vec3(0.0);
    // Only inside its box, as a cloud alone is marched (the border would lend half an edge voxel outside).
#define CLOUD(k)                                                                                         \
    if (k < kClouds) {                                                                                   \
      ClusterCloud c = cluster.clouds[k];                                                                \
      vec3 uvw = (position - c.boxMin.xyz) / c.boxSize.xyz;                                              \
      bool inside = all(greaterThanEqual(uvw, vec3(0.0))) && all(lessThanEqual(uvw, vec3(1.0)));       \
      vec3 local = densityCoordinates(uvw, uint(c.cells.w));                                             \
      float density = inside ? blendDensityPair(texture(pairs##k, local).rg, c.optics.w) : 0.0;          \
      if (density > kEmptyDensity) {                                                                     \
        vec4 lightTexel = texture(light##k, uvw);                                                        \
        /* The escape models' light in the log domain (lightTexel in light_sweep_common.glsl). */         \
        float logLight = c.model.x != 0.0 ? sunLogLight(light##k, pairs##k, uvw, sunSteps[k], uint(c.cells.w), c.optics.w) \
                                          : log2(max(lightTexel.r, kMinLight));                          \
        float skyOrders = c.model.w != 0.0 ? texture(sky##k, uvw).r : 0.0;                               \
        vec4 s = cloudSource(c, density, lightTexel, logLight, skyOrders, cosTheta, sunLight, ambient, uvw.y); \
        sigma += s.w;                                                                                    \
        source += s.w * s.rgb;                                                                           \
      }                                                                                                  \
    }
    CLOUD(0)
    CLOUD(1)
    CLOUD(2)
    CLOUD(3)
#undef CLOUD
    if (sigma <= 0.0) continue;
    float segment = min(stepLength, end - t);
    float stepTransmittance = exp(-sigma * segment);
    radiance += transmittance * (source / sigma) * (1.0 - stepTransmittance);
    depthSum += transmittance * (1.0 - stepTransmittance) * t;
    transmittance *= stepTransmittance;
  }
  if (transmittance < cluster.params.x) transmittance = 0.0;
  float haze = hazeAmount(start, origin.y + start * direction.y);
  radiance = mix(radiance, hazeRadiance(direction) * (1.0 - transmittance), haze);
  outColor = vec4(radiance, transmittance);
  outDepth = vec4(depthSum / kCloudDepthUnit, 0.0, 0.0, transmittance);
}
