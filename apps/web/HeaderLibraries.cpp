// The implementations of the header-only loaders render/ uses (Debian's
// headers, copied into the web-deps prefix): natively they come from
// libtinyobjloader.so and libtinygltf.so, which the browser build lacks.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
