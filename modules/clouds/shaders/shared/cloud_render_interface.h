// Constants and layouts shared by the clouds' lighting and rendering C++ and GLSL.
#ifndef VKCLOUDS_SHARED_CLOUD_RENDER_INTERFACE_H
#define VKCLOUDS_SHARED_CLOUD_RENDER_INTERFACE_H
#include "shared/interop.h"

SHARED_BEGIN(clouds::shared)

SHARED_CONST(float, kPi, 3.14159265358979f);
SHARED_CONST(float, kLog2E, 1.44269504088896f);  // log2(e): log2 of a transmittance is -kLog2E times its optical depth
// |g| of a Henyey-Greenstein lobe is clamped to this: at |g| = 1 the lobe is a
// delta and its peak infinite; at 0.999 the peak is 1.6e5 / sr, finite in float.
SHARED_CONST(float, kMaxPhaseG, 0.999f);

// A cloud drawn turned about the vertical by quarter turns, or mirrored (an
// instance that looks different from its source): its box stays axis-aligned
// in the world and every density lookup maps the box's coordinates (uvw in
// [0, 1]^3, world axes) to the density's. `orientation`: quarter turns
// clockwise seen from above (0-3; the density's +x turns to the world's +z),
// plus 4 to mirror the density's x first. 0 is the identity, bit for bit.
// The map's linear part, for directions (exact: components swap and change
// sign; 0 - v rather than -v, so a zero stays +0 and the march's brick
// skipping, which divides by the direction, keeps its sign).
SHARED_FUNCTION vec3 densityDirection(vec3 d, uint orientation) {
  uint turns = orientation & 3u;
  float x = d.x, z = d.z;
  if (turns == 1u) { x = d.z; z = 0.0f - d.x; }
  if (turns == 2u) { x = 0.0f - d.x; z = 0.0f - d.z; }
  if (turns == 3u) { x = 0.0f - d.z; z = d.x; }
  if ((orientation & 4u) != 0u) x = 0.0f - x;
  return vec3(x, d.y, z);
}
// The map: the linear part, then 1 added on each axis it flips (where the
// direction of (-1, -1, -1) comes out +1), so a flipped u is 1 - u exactly.
SHARED_FUNCTION vec3 densityCoordinates(vec3 uvw, uint orientation) {
  return densityDirection(uvw, orientation) + max(densityDirection(vec3(-1.0f), orientation), vec3(0.0f));
}

// The light volume, swept along the sun's dominant axis: by rays (one
// dispatch; a workgroup carries kLightRays x kLightRays rays through every
// slice and fills the cells between them), or one slice per dispatch (the
// baseline, kLightWorkgroupX x kLightWorkgroupY cells a workgroup).
SHARED_CONST(uint, kLightWorkgroupX, 8u);
SHARED_CONST(uint, kLightWorkgroupY, 8u);
SHARED_CONST(uint, kLightRays, 16u);
// Ray positions and the step's b and c components are in units of
// 2^-kLightFixedBits cells, so integer arithmetic decides exactly which
// workgroup owns a cell.
SHARED_CONST(int, kLightFixedBits, 16);

// floor(n / d) for d > 0 (integer division truncates towards zero in both languages).
SHARED_FUNCTION int lightFloorDivide(int n, int d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }

// The sweep steps k at which ray `ray` of the lattice (along one axis at
// ray - k step cells, step = fixedStep 2^-kLightFixedBits) lies inside the
// box, [-0.5, cells - 0.5]: x to y, none when x > y. Exact, so the GPU and
// the CPU reference reset and carry the same rays at the same steps.
SHARED_FUNCTION ivec2 lightRayStepsInside(int ray, int fixedStep, int cells) {
  int unit = 1 << kLightFixedBits;
  int low = ray * unit + unit / 2;                // position >= -0.5         <=>  k step <= low
  int high = ray * unit + unit / 2 - cells * unit;  // position <= cells - 0.5  <=>  k step >= high
  if (fixedStep == 0) return high <= 0 && low >= 0 ? ivec2(0, 1 << 30) : ivec2(1, 0);
  if (fixedStep > 0) return ivec2(-lightFloorDivide(-high, fixedStep), lightFloorDivide(low, fixedStep));
  return ivec2(-lightFloorDivide(low, -fixedStep), lightFloorDivide(-high, -fixedStep));
}

// A ray's light is what enters the box (the sunlit map, or 1) until the ray
// has been inside it, then it is carried, also after it leaves on the far side.
SHARED_FUNCTION bool lightRayEntered(ivec2 insideB, ivec2 insideC, int k) {
  int first = insideB.x > insideC.x ? insideB.x : insideC.x;
  int last = insideB.y < insideC.y ? insideB.y : insideC.y;
  return first <= last && k >= first;
}
// A sweep step's density samples at most (lightStepSamples; a specialization constant of both kernels).
SHARED_CONST(uint, kMaxLightStepSamples, 2u);
struct LightSweepPush {
  uvec4 size;      // light grid X, Y, Z, w: per slice the slice computed
  uvec4 axes;      // a (dominant), b, c (the slice's axes), sweep sign (1: towards +a, 0: towards -a)
  vec4 step;       // the offset to the predecessor point, in light cells (xyz), w: segment length in metres
  vec4 optics;     // x: extinction per metre at density 1, y: albedo, z: forward fraction, w: density blend factor
  // The light arriving from outside the box (other clouds' shadow, or 1): a
  // sun-space map sampled at (dot(sunlitU.xyz, p) + sunlitU.w, dot(sunlitV.xyz, p) + sunlitV.w)
  // for a point p in light cells (cell q's centre at q).
  vec4 sunlitU;
  vec4 sunlitV;
  uvec4 orientation;  // x: the density's orientation in the box (densityCoordinates); the light grid is along the world's axes;
                      // by rays y, z: the sweep steps [y, z) this dispatch carries the rays through (a spread update's share)
  ivec4 rays;         // by rays: xy: the step along b, c in fixed point; zw: workgroup (0, 0)'s first ray along b, c
};

// The light volume's third channel, the cloud's visibility from each light
// cell (light_visibility.h), one dispatch per world axis, an invocation per
// column of cells along it.
SHARED_CONST(uint, kVisibilityWorkgroup, 8u);
// The visibility's scratch (light_visibility.h): per cell a float pair, then per column along x one, then, from
// this pair on (256 bytes aligned, as a texel view's offset must be), the z pass's visibility a float a cell, which
// the orders' passes read through a view of their own.
SHARED_FUNCTION uint visibilityRegionPair(uint cells, uint xColumns) { return (cells + xColumns + 31u) / 32u * 32u; }
struct LightVisibilityPush {
  uvec4 size;     // light grid X, Y, Z, w: the density's orientation (the axis walked is the pass, a specialization constant)
  vec4 optics;    // x: optical depth of one light cell along the axis at density 1, y: density blend factor, z: x's along x
  uvec4 rows;     // x: the first row of columns this dispatch walks (a part of its pass: light_columns.glsl)
};

// The orders model's scattering orders (light_orders.h): an iteration is one
// dispatch per world axis, an invocation per column, as the visibility's. It
// moves X this many times the step a plain iteration would (kept at 0 or
// more): on the scene set's clouds a plain one falls 4-16% short of the fixed
// point after 20, this 1-5% (docs/clouds_rendering.md).
SHARED_CONST(float, kOrdersOverRelaxation, 1.8f);
struct LightOrdersPush {
  uvec4 size;     // light grid X, Y, Z
  uvec4 rows;     // x: the first row of columns this dispatch walks (a part of its pass: light_columns.glsl)
  vec4 optics;    // x: optical depth of one light cell along the axis at density 1, y: albedo / 4 pi (the sun's
                  // first scattering's source per unit light), z: the albedo the orders so far scatter again with (0:
                  // none yet), w: the albedo (the sky's first scattering's source per unit visibility)
};

// What the clouds' passes know of the host's view (uniform buffer, binding 0):
// the module's own block, filled from the public vkclouds::View, so it depends
// on no engine's frame layout or sky model. Only vec4/mat4 members (std140 = C++).
struct CloudViewUniforms {
  mat4 viewProjection;         // world to Vulkan clip space (y down, depth in [0, 1])
  mat4 inverseViewProjection;
  vec4 cameraPosition;         // xyz metres, w unused
  vec4 cameraForward;          // xyz: the unit direction the camera looks along (world), w unused
  vec4 depthToDistance;        // distance along cameraForward of what lies at depth d: y / (d + x) (perspective)
  vec4 depth;                  // x: depth of the near plane, y: depth where nothing was drawn (the far plane), z: 1 when reversed, w unused
  vec4 sunDirection;           // xyz unit vector towards the sun, w unused
  vec4 sunRadiance;            // rgb: E / pi, what a white Lambertian surface facing the sun sends back
  vec4 ambientRadiance;        // rgb: the sky light a cloud's ambient term scales
  vec4 hazeZenith;             // rgb haze radiance looking up, w: haze density per metre at height 0
  vec4 hazeHorizon;            // rgb haze radiance at the horizon, w: the density's height falloff per metre
  // The march-resolution pixel a march target's pixel stands for: floor(fragment) * x + (y, z). Temporal
  // reprojection marches one pixel of each x by x block a frame into a target x times smaller; else (1, 0, 0).
  vec4 marchPixels;
};

// The clouds' depth, written beside their colour by the marches: kilometres
// along the ray weighted by the opacity each sample adds, premultiplied and
// blended like the colour (dst = src + src.a dst), so it sums to
// depth * (1 - transmittance) over all the clouds of a pixel.
SHARED_CONST(float, kCloudDepthUnit, 1000.0f);

// Multiple-scattering octaves a cloud may use (1: single scattering); ClusterCloud holds this many.
SHARED_CONST(uint, kMaxScatteringOctaves, 8u);

// The least light the light image's log2 channel holds (light_sweep_common.glsl's lightTexel).
SHARED_CONST(float, kMinLight, 1e-30f);

// The escape model's constants (scattering.h), fitted to path-traced clouds
// with albedo 0.9 to 0.99 (tools/reference/fit_escape.py): its octaves'
// exponents scale as (kappa / kappa at albedo 0.95 and g 0.3)^power, and its
// sky light falls off as V^(kEscapeSkyDecay kappa).
SHARED_CONST(float, kEscapeDecayReference, 0.3274f);
SHARED_CONST(float, kEscapeDecayPower, 0.31f);
SHARED_CONST(float, kEscapeSkyDecay, 0.63f);
SHARED_FUNCTION float escapeDecayScale(float kappa) { return pow(kappa / kEscapeDecayReference, kEscapeDecayPower); }
// The power P of the escape model's octave i (1 to octaves - 1) in its exponent s a^P, weight (albedo b)^P
// times escapeOctaveShare and asymmetry c^P g: the octaves spread evenly in P over [1, 2], where the model was
// fitted with two (P = 1 and 2), so more octaves refine the same light instead of adding to it.
SHARED_FUNCTION float escapeOctavePower(uint octave, uint octaves) {
  return octaves <= 2u ? 1.5f : 1.0f + float(octave - 1u) / float(octaves - 2u);
}
SHARED_FUNCTION float escapeOctaveShare(uint octaves) { return 2.0f / float(octaves - 1u); }

// Drawing one cloud: its box is rasterised (back faces) and ray marched.
struct CloudDrawPush {
  vec4 boxMin;     // xyz world metres, w: transmittance at which the march stops
  vec4 boxSize;    // xyz metres, w: samples per cell along the axis whose cells the ray crosses fastest (marchStepLength)
  vec4 optics;     // x: extinction per metre at density 1, y: albedo, z: ambient strength, w: density blend factor
  vec4 phase;      // x: g1, y: g2, z: weight of lobe 2, w: jitter amplitude (0 or 1)
  uvec4 march;     // x: max steps, y: frame index, zw: render-target size in pixels
  vec4 cells;      // xyz: grid cells per metre along each world axis, w: the scattering orders' weight (Orders; else 0)
  vec4 multiple;   // multiple scattering per octave: x extinction scale a, y weight b, z asymmetry scale c, w escape beta
  uvec4 bricks;    // occupancy brick counts X, Y, Z of the density grid, w: the density's orientation (densityCoordinates)
};

// Clouds a few pixels across (CloudQuality::tinyCloudPixels) are marched in
// one draw (tiny_cloud_march.*.glsl) from a coarse copy of their density
// pairs, light and sky orders: a slot of kTinySlotCells a side in an atlas
// (tiny_cloud_atlas.h), in the box's axes (the density's orientation undone),
// which one draw can read for every cloud. The light and sky orders fill the
// slot's first min(light cells, kTinySlotCells) texels along each axis: a
// light that fits is copied texel for texel.
SHARED_CONST(uint, kTinySlotCells, 8u);
// The light's texels in a slot along x, y, z, 4 bits each (a TinyCloudDraw's and TinyShadowDraw's slot.w).
SHARED_FUNCTION uvec3 slotLightCells(uint packed) { return uvec3(packed & 15u, (packed >> 4u) & 15u, (packed >> 8u) & 15u); }

// One cloud of a batched march: what the march's push holds (its orientation
// 0 and one brick, the atlas having neither), where it is drawn and its slot.
struct TinyCloudDraw {
  CloudDrawPush cloud;
  vec4 rect;   // the pixels it covers, in normalized device coordinates: x0, y0, x1, y1
  uvec4 slot;  // xyz: the slot's first texel in the atlas, w: its light's texels (slotLightCells)
};

// One cloud of the batched shadow map draw (tiny_cloud_shadow.*.glsl): its box, its footprint and its slot.
struct TinyShadowDraw {
  vec4 boxMin;   // xyz world metres
  vec4 boxSize;  // xyz metres
  vec4 rect;     // the map texels its shadow falls on, in normalized device coordinates: x0, y0, x1, y1
  uvec4 slot;    // xyz: the slot's first texel in the atlas, w: its light's texels (slotLightCells)
};

// Copying one cloud into its slot of the atlas.
struct TinyBakePush {
  uvec4 slot;  // xyz: the slot's first texel, w: the density's orientation (densityCoordinates)
  uvec4 taps;  // x: density taps along each axis, 2 for a grid finer than the slot, else 1 (the texel's centre);
               // y: the light's texels in the slot (slotLightCells)
};

// The clouds' shadow map: one draw a cloud into a sun-space map, each texel a
// ray towards the sun; the cloud multiplies in its own share of the light
// (its light volume's second channel) where that ray leaves its box on the
// ground side.
struct CloudShadowPush {
  vec4 origin;   // xyz: the world point at the map's centre
  vec4 axisU;    // xyz: world metres from the map's left edge to its right
  vec4 axisV;    // xyz: from the top edge to the bottom
  vec4 sun;      // xyz: unit direction towards the sun
  vec4 boxMin;   // xyz world metres
  vec4 boxSize;  // xyz metres
  uvec4 size;    // xy: map texels
};

// Clouds whose boxes interpenetrate are marched together, sample by sample
// (cloud_march_cluster.frag.glsl), up to this many in one draw.
SHARED_CONST(uint, kMaxClusterClouds, 4u);

// One cloud of a cluster (std140: vec4 members only).
struct ClusterCloud {
  vec4 boxMin;    // xyz world metres
  vec4 boxSize;   // xyz metres
  vec4 optics;    // x: extinction per metre at density 1, y: albedo, z: ambient strength, w: density blend factor
  vec4 phase;     // x: g1, y: g2, z: weight of lobe 2, w: the scattering orders' weight (Orders; else 0)
  vec4 cells;     // xyz: grid cells per metre along each world axis, w: the density's orientation (densityCoordinates)
  vec4 model;     // x: 1 the escape or orders model (scattering.h), 0 the octaves model; y beta, z the sky's exponent,
                  // w: 1 the orders model (its sky lights by V + X_sky)
  // Octave i (component i % 4 of element i / 4): its exponent of the light, weight (0 past the cloud's octaves)
  // and asymmetry scale, as MultipleScattering gives them: computed once a frame, not at every sample.
  vec4 octaveExponent[2];
  vec4 octaveWeight[2];
  vec4 octaveAsymmetry[2];
};

// A cluster's uniform block: its clouds and the march's settings.
struct ClusterUniforms {
  ClusterCloud clouds[kMaxClusterClouds];
  uvec4 march;   // x: max steps, y: frame index, zw: render-target size in pixels
  vec4 params;   // x: transmittance at which the march stops, y: samples per cell, z: jitter amplitude, w: clouds
};

// Empty-space skipping: one flag per brick of density voxels, set where any
// voxel of the brick or its one-voxel border exceeds kEmptyDensity in either
// half of the density pair. A sample in an unflagged brick is at most
// kEmptyDensity whatever the filtering, so the march skips the brick exactly.
SHARED_CONST(float, kEmptyDensity, 1e-4f);

// Composite of half-resolution clouds onto the full-resolution HDR image.
struct CompositePush {
  vec4 scale;  // xy: low-res size, zw: 1 / low-res size
};

// Temporal reprojection's resolve (cloud_resolve.frag.glsl): the march-resolution image from this frame's
// sparse march (one pixel of each n x n block) and the last frame's resolved image.
struct ResolvePush {
  mat4 previousViewProjection;  // the last frame's world to clip
  ivec4 pattern;                // x: n, yz: this frame's pixel within each block, w: 1 when the history holds a frame
  vec4 sizes;                   // xy: march resolution, zw: sparse target size
  vec4 params;                  // x: the weight of a fresh sample against history that agrees with it, y: how far the sun
                                // moved (0-1), z: the relative change from which a fresh sample replaces its history, w unused
  vec4 texel;                   // xy: 1 / march resolution (as CompositePush::scale.zw: the same texel centres), zw unused
};

SHARED_END

#endif
