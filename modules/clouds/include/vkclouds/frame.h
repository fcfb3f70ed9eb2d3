#pragma once
// vkclouds: what the host hands the module each frame, as plain data it owns:
// the view (matrices, depth convention, light) and its target images.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "vkclouds/cloud.h"
#include "vkclouds/export.h"

namespace vkclouds {

enum class DepthDirection {
  Standard,  // 0 at the near plane, 1 at the far plane (depth test LESS)
  Reversed,  // 1 at the near plane, 0 at the far plane (depth test GREATER)
};

struct View {
  // Column-major 4x4 matrices (as GLM and GLSL store them): world to view,
  // and view to Vulkan clip space (x right, y down, depth in [0, 1] as `depth` says).
  float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  Vec3 cameraPosition;  // world metres; must match `view`
  DepthDirection depth = DepthDirection::Reversed;
  bool infiniteFar = true;  // the projection has no far plane (what the host clears depth to is "nothing")
  Vec3 sunDirection{0.0f, 1.0f, 0.0f};  // towards the sun (normalised by the module)
  Vec3 sunRadiance{1.0f, 1.0f, 1.0f};   // E / pi: what a white Lambertian surface facing the sun sends back
  Vec3 ambientRadiance{0.3f, 0.35f, 0.45f};  // the sky light that clouds' ambient term scales
  // Aerial perspective over the clouds (0: none): density per metre at height 0, thinning with height.
  float hazeDensity = 0.0f, hazeHeightFalloff = 0.0f;
  Vec3 hazeZenith, hazeHorizon;  // the haze's radiance looking up and at the horizon
  uint64_t frameIndex = 0;       // moves the march's jitter along
};

// One of the host's images, the state it is in when the module's commands
// start and the state it must be left in. The module's first barrier on it
// waits for `stagesBefore`/`accessBefore` (defaults: everything before), its
// last one makes its writes visible to `stagesAfter`/`accessAfter`.
struct TargetImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;  // 2D, one level and layer; for depth, the depth aspect only
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;  // as created: colour needs COLOR_ATTACHMENT, depth needs SAMPLED
  uint32_t width = 0, height = 0;
  VkImageLayout layoutBefore = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout layoutAfter = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 stagesBefore = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkAccessFlags2 accessBefore = VK_ACCESS_2_MEMORY_WRITE_BIT;
  VkPipelineStageFlags2 stagesAfter = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkAccessFlags2 accessAfter = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
};

struct Targets {
  TargetImage color;  // the clouds blend over it: a float, UNORM or sRGB format that supports blending
  TargetImage depth;  // read only: what the host drew stops the clouds' rays
};

// How a light update sweeps a cloud's light volume: by rays towards the sun, or one slice a dispatch as the
// paper does (the baseline the rays are measured against; slower, and whole in the frame it is due).
enum class LightSweep { Rays, PerSlice };

// The speed/accuracy knobs (docs/clouds_rendering.md measures each).
struct Quality {
  double samplesPerVoxel = 1.0;       // ray-march samples per cell
  uint32_t maxSteps = 1024;           // ray-march steps per pixel and cloud at most
  double lightScale = 0.5;            // light-volume resolution: 1, 0.5 or 0.25 of the density grid
  double lightUpdateInterval = 0.1;   // seconds between light updates while a density changes (0: every frame)
  uint32_t densityRadius = 1;         // density smoothing radius, cells (clouds that set none)
  double renderScale = 0.5;           // 1: full resolution; 0.5: half, with an edge-aware upsample
  bool jitter = true;                 // per-frame jittered ray start against banding
  double transmittanceCutoff = 0.01;  // a ray stops when less than this shows through
  // Large scenes: a cloud outside the view or farther than maxDistance is not
  // drawn, lit or stepped (its simulation pauses); the CA steps and light
  // updates of the clouds in view share a budget, nearest and largest first.
  double maxDistance = 100000.0;  // metres
  double updateBudgetMs = 4.0;    // estimated GPU ms a frame (docs/large_scenes.md); 0: no limit
  uint32_t catchUpSteps = 8;      // missed CA steps a cloud runs at most when back in view or behind its budget
  // Level of detail: a cloud whose cells cover fewer than lodPixelsPerCell
  // pixels marches proportionally fewer samples (never below lodMinimum of
  // them) and relights proportionally more rarely; continuous, so nothing pops. 0: off.
  double lodPixelsPerCell = 2.0;
  double lodMinimum = 0.25;
  // The clouds' shadow on the ground (Context::recordShadows).
  uint32_t shadowMapSize = 512;     // texels a side
  double shadowDistance = 20000.0;  // metres a side, centred under the camera
  // A cloud in another's shadow is darker: its light holds the shadow of the clouds between it and the sun.
  bool interCloudShadows = true;
  // Temporal reprojection: one of every `temporal` pixels is ray marched a
  // frame, the rest reprojected from the last frame (one view a Context):
  // 1 (off), 4 or 16 (docs/clouds_rendering.md).
  uint32_t temporal = 4;
  // The frames a cloud's light update is spread over once it is lit (0 to 16; 1: all in the frame it is due):
  // no frame carries a whole update, and the light lags that many frames. 0: as many as keep each frame's share
  // of the update's estimated cost within updateBudgetMs, and at least 3 for an update of half of it or more (at
  // most 16; 1 with no budget): a small cloud's update is whole, a 64^3 cloud's over 3 frames at medium, a 256^3
  // cloud's over 16 (docs/clouds_rendering.md).
  uint32_t lightUpdateFrames = 0;
  LightSweep lightSweep = LightSweep::Rays;  // PerSlice takes lightUpdateFrames 0 or 1 only
  // The Orders model's iterations of its scattering orders a light update takes on from the last (1 to 16; a
  // first light takes 20): more, and a changing cloud's light is closer to converged (docs/clouds_rendering.md).
  uint32_t scatteringOrders = 1;
  // A cloud whose box covers at most this many pixels across is marched with the other tiny clouds in one draw,
  // from a coarse copy (docs/large_scenes.md): on a CPU driver its own draw costs more than its pixels. 0: off.
  double tinyCloudPixels = 16.0;
  // A large grid's light is coarser than lightScale (to 1/4 of the density's cells at most, keeping 32 cells along
  // its longest side) while a light cell spans at most this many optical depths at the density's peak: a 256^3
  // cloud in the default box then has a 64^3 light, not a 128^3 one (docs/clouds_rendering.md). 0: lightScale alone.
  double lightCellDepth = 1.5;
  // With renderScale 0.5, clouds whose screen rectangle holds at most this many pixels are marched at full
  // resolution: small on screen, half resolution loses most of their detail, and every pixel costs little
  // (back to full only at half this many, so a view about the budget does not switch to and fro). 0: off.
  double fullResolutionPixels = 16384.0;
};

enum class QualityPreset { Low, Medium, High, Ultra };
VKCLOUDS_API Quality qualityPreset(QualityPreset preset);
// One line naming every knob and its value, for logs.
VKCLOUDS_API std::string describe(const Quality& quality);

}  // namespace vkclouds
