# sw_scene: glTF 2.0 files to sw::scene::Scene (CPU data only, no Vulkan).
add_library(sw_scene STATIC
  gltf_loader.cpp       # loadGltf: the order of the conversion steps
  gltf_document.cpp     # file bytes, GLB header, tinygltf invocation, file access policy
  gltf_extensions.cpp   # the table of known extensions: decoded, ignored or refused
  meshopt_views.cpp     # EXT_meshopt_compression: compressed buffer views decoded
  texture_transform.cpp # KHR_texture_transform: a material's UV map
  image_loading.cpp     # bounds-checked image decoding, conversion to RGBA8
  accessor_reader.cpp   # accessor/bufferView validation and reading (incl. sparse)
  mesh_conversion.cpp   # primitives: attributes, indices, topology
  vertex_generation.cpp # flat/smooth normals, tangents
  material_conversion.cpp # images, samplers, textures, materials
  scene_graph.cpp       # nodes, cameras, lights, hierarchy, default scene
  skin_animation.cpp    # skins, animations: references and key data checked
  animation_sampling.cpp # a sampler's value at a time; skinning of vertices
  scene_merge.cpp       # one scene appended to another (characters in a level)
  extras_json.cpp       # tinygltf::Value to JSON text
  load_context.cpp      # error messages
  scene.cpp             # Scene::worldBounds, firstCameraNode
)
target_include_directories(sw_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# tinygltf's default image loader lives in libtinygltf, which links stb_image;
# we call stbi_info_from_memory ourselves to refuse huge images before decoding.
find_library(SW_STB_LIBRARY NAMES stb REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)   # Debian's libmeshoptimizer-dev
find_package(nlohmann_json CONFIG REQUIRED)   # gltf_document.cpp patches buffers without a uri

target_link_libraries(sw_scene
  PUBLIC sw_warnings glm::glm
  PRIVATE TinyGLTF::TinyGLTF ${SW_STB_LIBRARY} meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json)
