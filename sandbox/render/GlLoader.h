#pragma once
// Loads the OpenGL 3.3 core functions (glad 2) for the context that is current. Called
// once per context, with that context's own lookup: OSMesaGetProcAddress off-screen,
// glfwGetProcAddress in a window. Nothing here includes a GL header, so the OSMesa and
// GLFW files can use this without mixing glad with GL/gl.h.

namespace tether::render {

using GlProcedure = void (*)();
using GlProcedureLookup = GlProcedure (*)(const char* name);

// Throws RenderError when the context does not offer OpenGL 3.3.
void loadGlFunctions(GlProcedureLookup lookup);

}  // namespace tether::render
