// terrain_gen: writes the demo terrain as a binary glTF (.glb): a heightfield
// of fractal gradient noise with ridged mountains and a lake, coloured per
// vertex by height and slope. The build runs it to produce bin/terrain.glb.
#include <CLI/CLI.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <sstream>
#include <vector>

#include <glm/glm.hpp>

#include "engine/cli/checks.h"
#include "engine/core/input_error.h"
#include "engine/platform/file_output.h"
#include "engine/scene/level_of_detail.h"
#include "tools/terrain_gen/terrain_chunks.h"

namespace {

uint32_t hash(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Gradient noise in [-1, 1] on an integer lattice (Perlin's scheme).
float gradientNoise(glm::vec2 p, uint32_t seed) {
  const glm::vec2 cell = glm::floor(p);
  const glm::vec2 f = p - cell;
  auto gradient = [&](glm::vec2 corner) {
    const auto ix = static_cast<uint32_t>(static_cast<int32_t>(corner.x));
    const auto iy = static_cast<uint32_t>(static_cast<int32_t>(corner.y));
    const float angle = static_cast<float>(hash(ix * 73856093u ^ hash(iy * 19349663u ^ seed)) & 0xffffu) / 65536.0f * 6.2831853f;
    return glm::dot(glm::vec2(std::cos(angle), std::sin(angle)), p - corner);
  };
  const glm::vec2 u = f * f * f * (f * (f * 6.0f - 15.0f) + 10.0f);
  const float a = gradient(cell), b = gradient(cell + glm::vec2(1, 0));
  const float c = gradient(cell + glm::vec2(0, 1)), d = gradient(cell + glm::vec2(1, 1));
  return glm::mix(glm::mix(a, b, u.x), glm::mix(c, d, u.x), u.y) * 1.41f;
}

float fbm(glm::vec2 p, uint32_t seed, int octaves, bool ridged) {
  float sum = 0.0f, amplitude = 0.5f, norm = 0.0f;
  for (int o = 0; o < octaves; ++o) {
    float n = gradientNoise(p, seed + static_cast<uint32_t>(o) * 1013u);
    if (ridged) n = 1.0f - std::abs(n) * 2.0f;
    sum += n * amplitude;
    norm += amplitude;
    amplitude *= 0.5f;
    p = glm::mat2(1.6f, 1.2f, -1.2f, 1.6f) * p;
  }
  return sum / norm;
}

struct Settings {
  int grid = 129;           // vertices per side (lavapipe is triangle-bound: 257^2 costs 3x more)
  int chunk = 16;           // cells per side of a chunk: the renderer culls chunks outside the view
  int lodLevels = 3;        // levels of detail per chunk: cells of 1, 2, 4 grid cells
  float lodPixelError = 1.0f;
  int lodViewportHeight = 720;
  double extent = 4096.0;   // metres per side
  double relief = 700.0;    // metres from valley floor to the highest ridges
  double waterLevel = 35.0; // metres
  uint32_t seed = 7;
};

float heightAt(const Settings& s, glm::vec2 xz) {
  const glm::vec2 p = xz / static_cast<float>(s.extent) * 3.0f;
  const float hills = fbm(p, s.seed, 6, false) * 0.5f + 0.5f;
  const float ridges = fbm(p * 0.8f + glm::vec2(5.2f, 1.3f), s.seed + 99u, 5, true);
  // Mountains rise towards the far (-z) edge; a basin stays low near the centre-right.
  const float mountainMask = glm::smoothstep(-0.2f, -0.9f, xz.y / static_cast<float>(s.extent) * 2.0f);
  const float basin = std::exp(-glm::dot(xz - glm::vec2(700, 500), xz - glm::vec2(700, 500)) / 4.0e5f);
  float h = hills * 0.35f + mountainMask * std::max(ridges, 0.0f) * 0.9f - basin * 0.25f;
  return std::max(h, 0.0f) * static_cast<float>(s.relief);
}

// Colours are picked as sRGB (as they look); glTF vertex colours are linear.
float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

glm::vec4 colorFor(const Settings& s, float height, float slope, float variation) {
  const glm::vec4 meadow(0.3f, 0.42f, 0.16f, 1.0f), forest(0.16f, 0.26f, 0.12f, 1.0f);
  const glm::vec4 water(0.06f, 0.16f, 0.22f, 1.0f), sand(0.55f, 0.5f, 0.36f, 1.0f);
  const glm::vec4 grass = glm::mix(meadow, forest, glm::smoothstep(-0.15f, 0.25f, variation));
  const glm::vec4 dry(0.42f, 0.4f, 0.2f, 1.0f), rock(0.36f, 0.33f, 0.3f, 1.0f), snow(0.9f, 0.92f, 0.95f, 1.0f);
  const auto water_ = static_cast<float>(s.waterLevel);
  if (height <= water_ + 0.5f) return water;
  glm::vec4 c = glm::mix(sand, grass, glm::smoothstep(water_ + 2.0f, water_ + 15.0f, height));
  c = glm::mix(c, dry, glm::smoothstep(180.0f, 320.0f, height));
  c = glm::mix(c, rock, glm::smoothstep(0.45f, 0.75f, slope));
  c = glm::mix(c, snow, glm::smoothstep(520.0f, 600.0f, height) * (1.0f - glm::smoothstep(0.6f, 0.9f, slope)));
  return c;
}

template <typename T>
int appendView(tinygltf::Model& model, const std::vector<T>& data, int target) {
  tinygltf::Buffer& buffer = model.buffers[0];
  const std::size_t offset = (buffer.data.size() + 3) & ~std::size_t{3};
  buffer.data.resize(offset + data.size() * sizeof(T));
  std::memcpy(buffer.data.data() + offset, data.data(), data.size() * sizeof(T));
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = data.size() * sizeof(T);
  view.target = target;
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int appendAccessor(tinygltf::Model& model, int view, int componentType, int type, std::size_t count, bool normalized = false) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = componentType;
  accessor.type = type;
  accessor.count = count;
  accessor.normalized = normalized;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

// The heightfield's vertices, row after row (n per row, rows along +z).
struct GridVertices {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint8_t> colors;  // RGBA8, linear
};

// A chunk level's mesh as a primitive with its own vertices (vertices on
// chunk edges are duplicated), so each chunk and level is drawn on its own.
tinygltf::Primitive chunkPrimitive(tinygltf::Model& model, const GridVertices& grid, const terrain::ChunkMesh& mesh) {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint8_t> colors;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (uint32_t v : mesh.gridVertices) {
    positions.push_back(grid.positions[v]);
    normals.push_back(grid.normals[v]);
    uvs.push_back(grid.uvs[v]);
    colors.insert(colors.end(), grid.colors.begin() + std::ptrdiff_t(v * 4), grid.colors.begin() + std::ptrdiff_t(v * 4 + 4));
    lo = glm::min(lo, grid.positions[v]);
    hi = glm::max(hi, grid.positions[v]);
  }
  const auto count = positions.size();
  const int position = appendAccessor(model, appendView(model, positions, TINYGLTF_TARGET_ARRAY_BUFFER),
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count);
  model.accessors[position].minValues = {lo.x, lo.y, lo.z};
  model.accessors[position].maxValues = {hi.x, hi.y, hi.z};
  const int normal = appendAccessor(model, appendView(model, normals, TINYGLTF_TARGET_ARRAY_BUFFER),
                                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count);
  const int uv = appendAccessor(model, appendView(model, uvs, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                TINYGLTF_TYPE_VEC2, count);
  const int color = appendAccessor(model, appendView(model, colors, TINYGLTF_TARGET_ARRAY_BUFFER),
                                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, count, true);
  tinygltf::Primitive primitive;
  primitive.attributes = {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}, {"COLOR_0", color}};
  primitive.indices = appendAccessor(model, appendView(model, mesh.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
  primitive.material = 0;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  return primitive;
}

// Where each level of a chunk takes over (MSFT_screencoverage): level k is
// good enough once its error `errors[k]` projects to at most `pixelError`
// pixels on a `viewportHeight` pixel, 60 degree, 16:9 view.
std::vector<double> levelCoverage(const std::vector<float>& errors, float radius, const Settings& s) {
  const float cot = 1.0f / std::tan(glm::radians(30.0f)), aspect = 16.0f / 9.0f;
  std::vector<double> coverage;
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const float distance = errors[k] * cot * static_cast<float>(s.lodViewportHeight) / (2.0f * s.lodPixelError);
    // No error: the finer level is never needed.
    const float c = errors[k] == 0.0f ? engine::kNeverCovered : engine::screenCoverage(radius, distance, cot, aspect);
    coverage.push_back(coverage.empty() ? c : std::min<double>(c, coverage.back()));
  }
  coverage.push_back(0.0);  // the coarsest level at any distance
  return coverage;
}

// One chunk: a node and mesh per level, the first naming the others in MSFT_lod.
int addChunk(tinygltf::Model& model, const GridVertices& grid, const terrain::Heightfield& field,
             const terrain::ChunkRect& rect, const Settings& s, std::vector<std::size_t>& trianglesPerLevel) {
  std::vector<float> errors;
  std::vector<int> nodes;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (int level = 0, step = 1; level < s.lodLevels; ++level, step *= 2) {
    if (step > 1 && (rect.width % step != 0 || rect.depth % step != 0)) break;  // a level the chunk cannot take
    const terrain::ChunkMesh mesh = terrain::chunkMesh(field, rect, step);
    errors.push_back(terrain::chunkError(field, rect, mesh));
    trianglesPerLevel[static_cast<std::size_t>(level)] += mesh.indices.size() / 3;
    for (uint32_t v : mesh.gridVertices) {
      lo = glm::min(lo, grid.positions[v]);
      hi = glm::max(hi, grid.positions[v]);
    }
    tinygltf::Mesh gltfMesh;
    gltfMesh.name = "terrain chunk " + std::to_string(rect.i0) + "," + std::to_string(rect.j0) + " level " + std::to_string(level);
    gltfMesh.primitives.push_back(chunkPrimitive(model, grid, mesh));
    model.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.name = gltfMesh.name;
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    model.nodes.push_back(node);
    nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  tinygltf::Node& base = model.nodes[static_cast<std::size_t>(nodes.front())];
  if (nodes.size() > 1) {
    tinygltf::Value::Array ids, coverage;
    for (std::size_t k = 1; k < nodes.size(); ++k) ids.emplace_back(nodes[k]);
    for (double c : levelCoverage(errors, engine::boundingRadius(lo, hi), s)) coverage.emplace_back(c);
    tinygltf::Value::Object lod{{"ids", tinygltf::Value(ids)}};
    base.extensions["MSFT_lod"] = tinygltf::Value(lod);
    base.extras = tinygltf::Value(tinygltf::Value::Object{
        {"MSFT_screencoverage", tinygltf::Value(coverage)},
        {"lod_viewport_height", tinygltf::Value(static_cast<double>(s.lodViewportHeight))}});
  }
  return nodes.front();
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  std::string out = "terrain.glb";
  CLI::App app{"Writes the vkclouds demo terrain as a binary glTF heightfield."};
  app.add_option("--out", out, "output .glb file");
  app.add_option("--grid", s.grid, "vertices per side")->check(CLI::Range(2, 2049));
  app.add_option("--extent", s.extent, "metres per side")->check(engine::cli::FiniteRange(1.0, 1e6));
  app.add_option("--relief", s.relief, "height of the highest ridges in metres")->check(engine::cli::FiniteRange(0.0, 1e4));
  app.add_option("--seed", s.seed, "noise seed");
  app.add_option("--chunk", s.chunk, "cells per side of a chunk (one glTF primitive each, culled separately)")
      ->check(CLI::Range(1, 2048));
  app.add_option("--lod-levels", s.lodLevels, "levels of detail per chunk (1: none)")->check(CLI::Range(1, 6));
  app.add_option("--lod-pixel-error", s.lodPixelError, "a coarser level takes over where its height error is this many pixels")
      ->check(engine::cli::FiniteRange(0.01f, 100.0f));
  app.add_option("--lod-viewport-height", s.lodViewportHeight, "the view height in pixels that --lod-pixel-error refers to")
      ->check(CLI::Range(1, 16384));
  try {
    engine::cli::refuseEmptyValues(argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), 2);
  }
  try {
    engine::checkOutputPath(out, "--out");  // before the terrain is built
    // Each chunk is a glTF node and mesh per level with vertices of its own: --grid 2049 --chunk 1 made 4 million
    // of them and 24 GB before the out-of-memory killer stopped it.
    const long long perSide = (s.grid - 1 + s.chunk - 1) / s.chunk;
    if (constexpr long long kMaxChunks = 16384; perSide * perSide > kMaxChunks)
      throw engine::InputError("--grid " + std::to_string(s.grid) + " with --chunk " + std::to_string(s.chunk) + " makes " +
                               std::to_string(perSide * perSide) + " chunks, at most " + std::to_string(kMaxChunks) +
                               ": take a larger --chunk");
    // Level k takes cells of 2^k grid cells: a chunk they do not divide would get the level empty.
    if (const int coarsest = 1 << (s.lodLevels - 1); s.chunk % coarsest != 0)
      throw engine::InputError("--lod-levels " + std::to_string(s.lodLevels) + " needs --chunk a multiple of " +
                               std::to_string(coarsest) + ", got " + std::to_string(s.chunk));
  } catch (const engine::InputError& e) {
    std::cerr << "terrain_gen: " << e.what() << "\n";
    return 2;
  }

  const int n = s.grid;
  const float spacing = static_cast<float>(s.extent) / static_cast<float>(n - 1);
  std::vector<float> heights(std::size_t(n) * n);
  auto at = [&](int i, int j) -> float& { return heights[std::size_t(j) * n + i]; };
  auto xzOf = [&](int i, int j) {
    return glm::vec2(static_cast<float>(i) * spacing, static_cast<float>(j) * spacing) - glm::vec2(static_cast<float>(s.extent) * 0.5f);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) at(i, j) = std::max(heightAt(s, xzOf(i, j)), static_cast<float>(s.waterLevel));

  GridVertices grid;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::vec2 xz = xzOf(i, j);
      const float dx = at(std::min(i + 1, n - 1), j) - at(std::max(i - 1, 0), j);
      const float dz = at(i, std::min(j + 1, n - 1)) - at(i, std::max(j - 1, 0));
      const glm::vec3 normal = glm::normalize(glm::vec3(-dx, 2.0f * spacing, -dz));
      grid.positions.emplace_back(xz.x, at(i, j), xz.y);
      grid.normals.push_back(normal);
      grid.uvs.emplace_back(static_cast<float>(i) / static_cast<float>(n - 1), static_cast<float>(j) / static_cast<float>(n - 1));
      const float variation = fbm(xz / 600.0f, s.seed + 31u, 4, false);
      const glm::vec4 c = colorFor(s, at(i, j), 1.0f - normal.y, variation);
      for (int k = 0; k < 4; ++k) {
        const float linear = k < 3 ? srgbToLinear(c[k]) : c[k];
        grid.colors.push_back(static_cast<uint8_t>(std::lround(glm::clamp(linear, 0.0f, 1.0f) * 255.0f)));
      }
    }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "vkclouds terrain_gen";
  model.buffers.emplace_back();
  tinygltf::Material material;
  material.name = "terrain";
  material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  model.materials.push_back(material);
  terrain::Heightfield field{n, heights};
  std::vector<std::size_t> trianglesPerLevel(static_cast<std::size_t>(s.lodLevels), 0);
  model.scenes.push_back({});
  const int cells = n - 1;
  for (int cj = 0; cj < cells; cj += s.chunk)
    for (int ci = 0; ci < cells; ci += s.chunk) {
      const terrain::ChunkRect rect{ci, cj, std::min(s.chunk, cells - ci), std::min(s.chunk, cells - cj)};
      model.scenes[0].nodes.push_back(addChunk(model, grid, field, rect, s, trianglesPerLevel));
    }
  model.extensionsUsed.push_back("MSFT_lod");
  model.defaultScene = 0;

  tinygltf::TinyGLTF writer;
  std::ostringstream glb;
  try {
    if (!writer.WriteGltfSceneToStream(&model, glb, false, true)) throw engine::InputError("cannot encode '" + out + "'");
    engine::writeFileAtomically(out, glb.str());
  } catch (const engine::InputError& e) {
    std::cerr << "terrain_gen: " << e.what() << "\n";
    return 2;
  }
  std::cout << "terrain_gen: wrote " << out << " (" << n << "x" << n << " vertices, " << s.extent << " m, "
            << model.scenes[0].nodes.size() << " chunks; triangles per level:";
  for (std::size_t t : trianglesPerLevel) std::cout << " " << t;
  std::cout << ")\n";
  return 0;
}
