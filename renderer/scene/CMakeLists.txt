# sw_scene: glTF 2.0 files to sw::scene::Scene (CPU data only, no Vulkan).
add_library(sw_scene STATIC
  gltf_loader.cpp       # loadGltf: the order of the conversion steps
  gltf_document.cpp     # file bytes, GLB header, tinygltf invocation, file access policy
  json_patches.cpp      # what glTF allows and tinygltf refuses, patched around it
  gltf_extensions.cpp   # the table of known extensions: decoded, ignored or refused
  meshopt_views.cpp     # EXT_meshopt_compression: compressed buffer views decoded
  draco_primitives.cpp  # KHR_draco_mesh_compression: compressed primitives decoded
  draco_header.cpp      # a Draco stream's counts, checked before libdraco allocates for them
  extension_fields.cpp  # an extension object's fields, checked
  texture_transform.cpp # KHR_texture_transform: a material's UV map
  image_loading.cpp     # bounds-checked image decoding, conversion to RGBA8
  webp_images.cpp       # WebP decoding (libwebp)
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
# Debian's libdraco-dev, statically: libdraco.so exports a tinygltf of its own, built
# with other options, whose TinyGLTF has another layout; loaded beside Debian's, its
# symbols win and the loader crashes. From libdraco.a only what the decoder needs is
# linked, provided libtinygltf comes first on the line (TinyGLTF::TinyGLTF is listed
# before draco here; CTest build.one-tinygltf checks every program).
find_package(draco CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SW_WEBP REQUIRED IMPORTED_TARGET GLOBAL libwebp) # Debian's libwebp-dev (its encoder serves the tests)
find_package(nlohmann_json CONFIG REQUIRED)   # json_patches.cpp

target_link_libraries(sw_scene
  PUBLIC sw_warnings glm::glm
  PRIVATE TinyGLTF::TinyGLTF ${SW_STB_LIBRARY} meshoptimizer::meshoptimizer draco::draco_static PkgConfig::SW_WEBP nlohmann_json::nlohmann_json)
