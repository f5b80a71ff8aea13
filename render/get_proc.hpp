#pragma once

namespace ssfsrvm::render {

/// A GL loader such as OSMesaGetProcAddress or glfwGetProcAddress, adapted to return void*.
using GetProcAddressFn = void* (*)(const char* name);

}  // namespace ssfsrvm::render
