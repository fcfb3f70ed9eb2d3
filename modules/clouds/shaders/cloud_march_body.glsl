// The march of one cloud's box (cloud_march.frag.glsl), shared by the shaders
// that march a cloud from different sources. Expects, before it is included:
// `view` (CloudViewUniforms), `cloud` (CloudDrawPush), `sceneDepth`, the
// specialization constants kOctaves, kHalvingOctaves and kEscapeModel, and
//   void marchBegin()                      sets up `cloud` for this fragment;
//   bool marchBrickIsEmpty(ivec3 brick, ivec3 bricks)   empty-space flags;
//   vec2 marchDensityPair(vec3 uvw)        the density pair at density coordinates;
//   vec3 marchLightCells()                 the light volume's size in cells;
//   vec4 marchLightTexel(vec3 box)         the light volume at box coordinates;
//   float marchSunLogLight(vec3 box, vec4 sunStep, uint orientation, float blend)   (cloud_sun_step.glsl);
//   float marchSkyOrders(vec3 box)         the orders model's sky orders.
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outDepth;  // kCloudDepthUnit, premultiplied; alpha: the transmittance again

// Distance along the view ray to what the host drew, or +inf where it drew nothing. At
// half resolution this reads the full-resolution depth nearest the pixel's
// centre, as the composite does.
float sceneDistance(vec2 uv, vec3 direction) {
  return forwardDistance(texture(sceneDepth, uv).r) / dot(direction, view.cameraForward.xyz);
}

void main() {
  marchBegin();
  vec2 pixel = marchPixel();
  if (any(greaterThanEqual(pixel, vec2(cloud.march.zw)))) discard;  // a sparse target's last row or column
  vec2 uv = (pixel + 0.5) / vec2(cloud.march.zw);
  vec3 origin = view.cameraPosition.xyz;
  vec3 direction = viewRay(uv);

  vec3 boxMin = cloud.boxMin.xyz, boxSize = cloud.boxSize.xyz;
  vec2 hit = intersectBox(origin, direction, boxMin, boxMin + boxSize);
  float start = max(hit.x, 0.0);
  float end = min(hit.y, sceneDistance(uv, direction));
  if (end <= start) discard;

  float stepLength = marchStepLength(direction, cloud.cells.xyz, cloud.boxSize.w);
  float jitter = cloud.phase.w * interleavedGradientNoise(pixel + 0.5, cloud.march.y);
  vec3 sun = view.sunDirection.xyz;
  // sunRadiance is what a white Lambertian surface facing the sun sends back,
  // E / pi: the cloud scatters E p, hence the pi.
  vec3 sunLight = view.sunRadiance.rgb * kPi;
  float cosTheta = dot(direction, sun);
  vec3 ambientLight = view.ambientRadiance.rgb * cloud.optics.z;
  float sigmaScale = cloud.optics.x, albedo = cloud.optics.y, blend = cloud.optics.w;

  // The phase of each multiple-scattering octave depends on the view ray only.
  float octavePhase[kOctaves], octaveExponent[kOctaves];
  float decay = diffusionDecay(albedo, mix(cloud.phase.x, cloud.phase.y, cloud.phase.z));
  for (uint octave = 0u; octave < kOctaves; ++octave) {
    // Octave i's exponent s a^P, weight w^P and asymmetry c^P g (MultipleScattering::octavePower and after).
    bool escape = kEscapeModel != 0u && octave > 0u;
    float power = escape ? escapeOctavePower(octave, kOctaves) : float(octave);
    float weight = escape ? octaveFactor(albedo * cloud.multiple.y, power) * escapeOctaveShare(kOctaves) : octaveFactor(cloud.multiple.y, power);
    octavePhase[octave] = weight * phase(cosTheta, vec4(cloud.phase.xy * octaveFactor(cloud.multiple.z, power), cloud.phase.z, 0.0));
    octaveExponent[octave] = (escape ? escapeDecayScale(decay) : 1.0) * octaveFactor(cloud.multiple.x, power);
  }

  // The ray in the density's coordinates (the box's, turned or mirrored: densityCoordinates); the light volume and
  // the height are along the world's axes.
  ivec3 bricks = ivec3(cloud.bricks.xyz);
  uint orientation = cloud.bricks.w;
  vec3 boxOrigin = (origin - boxMin) / boxSize;
  vec3 uvwOrigin = densityCoordinates(boxOrigin, orientation);
  vec3 uvwDirection = densityDirection(direction / boxSize, orientation);
  vec4 sunStep = sunStepOf(sun, boxSize, marchLightCells(), cloud.cells.xyz * boxSize, sigmaScale);
  vec3 radiance = vec3(0.0);
  float transmittance = 1.0, depthSum = 0.0;
  for (uint i = 0u; i < cloud.march.x; ++i) {
    float t = start + (float(i) + jitter) * stepLength;
    if (t >= end || transmittance < cloud.boxMin.w) break;
    vec3 box = (origin + t * direction - boxMin) / boxSize;
    vec3 uvw = densityCoordinates(box, orientation);
    ivec3 brick = clamp(ivec3(uvw * vec3(bricks)), ivec3(0), bricks - 1);
    if (marchBrickIsEmpty(brick, bricks)) {
      // Empty brick: go on at the first sample past its far side (samples stay on the same lattice).
      vec3 far = (vec3(brick) + step(vec3(0.0), uvwDirection)) / vec3(bricks);
      vec3 leave = (far - uvwOrigin) / uvwDirection;
      float exit = min(min(leave.x, leave.y), leave.z);
      i = max(i, uint(max(ceil((exit - start) / stepLength - jitter), 1.0)) - 1u);
      continue;
    }
    float density = blendDensityPair(marchDensityPair(uvw), blend);
    if (density <= kEmptyDensity) continue;
    float segment = min(stepLength, end - t);
    float stepTransmittance = exp(-sigmaScale * density * segment);
    // Octave i sees light^(e_i): the light volume's transmittance at extinction e_i.
    vec4 lightTexel = marchLightTexel(box);
    float light = lightTexel.r, sunShare = 0.0, skyShare;
    if (kEscapeModel != 0u) {
      // Interpolated in the log domain (lightTexel in light_sweep_common.glsl), a step towards the sun.
      float logLight = marchSunLogLight(box, sunStep, orientation, blend), visibility = lightTexel.b;
      float multiple = 0.0;
      for (uint octave = 1u; octave < kOctaves; ++octave) multiple += octavePhase[octave] * exp2(octaveExponent[octave] * logLight);
      sunShare = octavePhase[0] * exp2(logLight) + (1.0 - powerOfShare(visibility, cloud.multiple.w)) * multiple +
                 cloud.cells.w * lightTexel.r;
      skyShare = kEscapeModel == 2u ? visibility + marchSkyOrders(box) : escapeSkyLight(visibility, kEscapeSkyDecay * decay);
    } else {
      if (kHalvingOctaves != 0u) {
        for (uint octave = 0u; octave < kOctaves; ++octave, light = sqrt(light)) sunShare += octavePhase[octave] * light;
      } else {
        float logLight = log2(max(light, kMinLight));
        for (uint octave = 0u; octave < kOctaves; ++octave) sunShare += octavePhase[octave] * exp2(octaveExponent[octave] * logLight);
      }
      // Darker at the bottom: a crude stand-in for the sky light the cloud above blocks.
      skyShare = mix(0.35, 1.0, box.y);
    }
    vec3 scattered = albedo * (sunLight * sunShare + ambientLight * skyShare);
    radiance += transmittance * scattered * (1.0 - stepTransmittance);
    depthSum += transmittance * (1.0 - stepTransmittance) * t;
    transmittance *= stepTransmittance;
  }

  // Below the cutoff the cloud counts as opaque, so the sun disk (2000x the sky)
  // does not shine through the last percent.
  if (transmittance < cloud.boxMin.w) transmittance = 0.0;
  // Aerial perspective: distant clouds fade into the horizon.
  float haze = hazeAmount(start, origin.y + start * direction.y);
  radiance = mix(radiance, hazeRadiance(direction) * (1.0 - transmittance), haze);
  outColor = vec4(radiance, transmittance);
  outDepth = vec4(depthSum / kCloudDepthUnit, 0.0, 0.0, transmittance);
}
