// The OpenGL functions PathLab calls, as an X-macro list:
//   #define PATHLAB_GL_ENTRY_POINT(name) ...
//   #include "viz/gl_entry_points.h"
// Under OSMesa, libepoxy cannot look functions up (it only knows GLX and EGL
// contexts), so headless_osmesa.cpp fills libepoxy's dispatch pointer of each
// function listed here from OSMesaGetProcAddress; any other GL function stops
// the program with a message naming it. tests/test_viz_headless_backends.cpp
// scans viz/ and app/ for GL calls and fails when this list misses one (or
// lists one nobody calls), so keep it sorted and add new calls here.
// No #pragma once: every #include expands the list again.

// libepoxy's own version and extension checks call these three.
PATHLAB_GL_ENTRY_POINT(glGetIntegerv)
PATHLAB_GL_ENTRY_POINT(glGetString)
PATHLAB_GL_ENTRY_POINT(glGetStringi)

// viz/ and app/.
PATHLAB_GL_ENTRY_POINT(glActiveTexture)
PATHLAB_GL_ENTRY_POINT(glAttachShader)
PATHLAB_GL_ENTRY_POINT(glBindBuffer)
PATHLAB_GL_ENTRY_POINT(glBindFramebuffer)
PATHLAB_GL_ENTRY_POINT(glBindRenderbuffer)
PATHLAB_GL_ENTRY_POINT(glBindTexture)
PATHLAB_GL_ENTRY_POINT(glBindVertexArray)
PATHLAB_GL_ENTRY_POINT(glBlendFuncSeparate)
PATHLAB_GL_ENTRY_POINT(glBlitFramebuffer)
PATHLAB_GL_ENTRY_POINT(glBufferData)
PATHLAB_GL_ENTRY_POINT(glCheckFramebufferStatus)
PATHLAB_GL_ENTRY_POINT(glClear)
PATHLAB_GL_ENTRY_POINT(glClearColor)
PATHLAB_GL_ENTRY_POINT(glCompileShader)
PATHLAB_GL_ENTRY_POINT(glCreateProgram)
PATHLAB_GL_ENTRY_POINT(glCreateShader)
PATHLAB_GL_ENTRY_POINT(glDeleteBuffers)
PATHLAB_GL_ENTRY_POINT(glDeleteFramebuffers)
PATHLAB_GL_ENTRY_POINT(glDeleteProgram)
PATHLAB_GL_ENTRY_POINT(glDeleteRenderbuffers)
PATHLAB_GL_ENTRY_POINT(glDeleteShader)
PATHLAB_GL_ENTRY_POINT(glDeleteTextures)
PATHLAB_GL_ENTRY_POINT(glDeleteVertexArrays)
PATHLAB_GL_ENTRY_POINT(glDepthFunc)
PATHLAB_GL_ENTRY_POINT(glDisable)
PATHLAB_GL_ENTRY_POINT(glDrawArrays)
PATHLAB_GL_ENTRY_POINT(glEnable)
PATHLAB_GL_ENTRY_POINT(glEnableVertexAttribArray)
PATHLAB_GL_ENTRY_POINT(glFramebufferRenderbuffer)
PATHLAB_GL_ENTRY_POINT(glFramebufferTexture2D)
PATHLAB_GL_ENTRY_POINT(glGenBuffers)
PATHLAB_GL_ENTRY_POINT(glGenFramebuffers)
PATHLAB_GL_ENTRY_POINT(glGenRenderbuffers)
PATHLAB_GL_ENTRY_POINT(glGenTextures)
PATHLAB_GL_ENTRY_POINT(glGenVertexArrays)
PATHLAB_GL_ENTRY_POINT(glGetProgramInfoLog)
PATHLAB_GL_ENTRY_POINT(glGetProgramiv)
PATHLAB_GL_ENTRY_POINT(glGetShaderInfoLog)
PATHLAB_GL_ENTRY_POINT(glGetShaderiv)
PATHLAB_GL_ENTRY_POINT(glGetUniformLocation)
PATHLAB_GL_ENTRY_POINT(glLinkProgram)
PATHLAB_GL_ENTRY_POINT(glPixelStorei)
PATHLAB_GL_ENTRY_POINT(glReadBuffer)
PATHLAB_GL_ENTRY_POINT(glReadPixels)
PATHLAB_GL_ENTRY_POINT(glRenderbufferStorage)
PATHLAB_GL_ENTRY_POINT(glScissor)
PATHLAB_GL_ENTRY_POINT(glShaderSource)
PATHLAB_GL_ENTRY_POINT(glTexImage2D)
PATHLAB_GL_ENTRY_POINT(glTexParameteri)
PATHLAB_GL_ENTRY_POINT(glTexSubImage2D)
PATHLAB_GL_ENTRY_POINT(glUniform1i)
PATHLAB_GL_ENTRY_POINT(glUniform2f)
PATHLAB_GL_ENTRY_POINT(glUniform3f)
PATHLAB_GL_ENTRY_POINT(glUniformMatrix4fv)
PATHLAB_GL_ENTRY_POINT(glUseProgram)
PATHLAB_GL_ENTRY_POINT(glVertexAttribPointer)
PATHLAB_GL_ENTRY_POINT(glViewport)
