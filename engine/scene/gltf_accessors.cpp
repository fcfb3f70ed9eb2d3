#include "engine/scene/gltf_accessors.h"

#include <cstring>

#include "engine/core/input_error.h"

namespace engine::gltf {
namespace {

struct View {
  const uint8_t* data;
  std::size_t stride;
  std::size_t count;
  int componentType;
  int components;
  bool normalized;
};

int componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw InputError(what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                     std::to_string(model.accessors.size()) + ")");
  return model.accessors[index];
}

View viewOf(const tinygltf::Model& model, int index, const std::string& what) {
  const tinygltf::Accessor& accessor = accessorAt(model, index, what);
  const std::string name = what + " (accessor " + std::to_string(index) + ")";
  if (accessor.sparse.isSparse) throw InputError(name + ": sparse accessors are not supported");
  if (accessor.bufferView < 0 || static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size())
    throw InputError(name + ": has no valid buffer view");
  const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    throw InputError(name + ": buffer view " + std::to_string(accessor.bufferView) + " names no valid buffer");
  const tinygltf::Buffer& buffer = model.buffers[view.buffer];
  // Every bound below is checked without a sum or product that could wrap (offsets near 2^64, counts near 2^62).
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    throw InputError(name + ": buffer view " + std::to_string(accessor.bufferView) + " spans bytes [" +
                     std::to_string(view.byteOffset) + ", " + std::to_string(view.byteOffset + view.byteLength) +
                     ") but buffer " + std::to_string(view.buffer) + " holds " + std::to_string(buffer.data.size()));
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type));
  const int size = componentSize(accessor.componentType);
  if (components <= 0 || size == 0) throw InputError(name + ": has an unknown type or component type");
  const std::size_t elementSize = static_cast<std::size_t>(components) * size;
  const std::size_t stride = view.byteStride ? view.byteStride : elementSize;
  if (accessor.count > 0 && (accessor.byteOffset > view.byteLength || elementSize > view.byteLength - accessor.byteOffset ||
                             accessor.count - 1 > (view.byteLength - accessor.byteOffset - elementSize) / stride))
    throw InputError(name + ": reads " + std::to_string(accessor.count) + " elements of " + std::to_string(elementSize) +
                     " bytes every " + std::to_string(stride) + " from byte " + std::to_string(accessor.byteOffset) +
                     " of buffer view " + std::to_string(accessor.bufferView) + ", which holds " + std::to_string(view.byteLength));
  return {buffer.data.data() + view.byteOffset + accessor.byteOffset, stride, accessor.count, accessor.componentType,
          components, accessor.normalized};
}

template <typename T>
T load(const uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof(T));
  return value;
}

float component(const View& view, const uint8_t* at) {
  switch (view.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load<float>(at);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return view.normalized ? load<uint8_t>(at) / 255.0f : load<uint8_t>(at);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return view.normalized ? load<uint16_t>(at) / 65535.0f : load<uint16_t>(at);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return view.normalized ? glm::max(load<int8_t>(at) / 127.0f, -1.0f) : load<int8_t>(at);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return view.normalized ? glm::max(load<int16_t>(at) / 32767.0f, -1.0f) : load<int16_t>(at);
    default:
      return static_cast<float>(load<uint32_t>(at));
  }
}

}  // namespace

std::vector<glm::vec4> readFloats(const tinygltf::Model& model, int accessor, int minComponents, int maxComponents,
                                  const std::string& what) {
  const View view = viewOf(model, accessor, what);
  if (view.components < minComponents || view.components > maxComponents)
    throw InputError(what + " (accessor " + std::to_string(accessor) + "): has " + std::to_string(view.components) +
                     " components, expected " + std::to_string(minComponents) +
                     (minComponents == maxComponents ? "" : " to " + std::to_string(maxComponents)));
  const int size = componentSize(view.componentType);
  std::vector<glm::vec4> values(view.count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (std::size_t i = 0; i < view.count; ++i)
    for (int c = 0; c < view.components; ++c) values[i][c] = component(view, view.data + i * view.stride + c * size);
  return values;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, const std::string& what) {
  const View view = viewOf(model, accessor, what);
  if (view.components != 1 || view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw InputError(what + " (accessor " + std::to_string(accessor) + "): indices must be unsigned scalars");
  std::vector<uint32_t> indices(view.count);
  for (std::size_t i = 0; i < view.count; ++i) {
    const uint8_t* at = view.data + i * view.stride;
    switch (view.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: indices[i] = load<uint8_t>(at); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: indices[i] = load<uint16_t>(at); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: indices[i] = load<uint32_t>(at); break;
      default: throw InputError(what + ": indices must be unsigned byte, short or int");
    }
  }
  return indices;
}

}  // namespace engine::gltf
