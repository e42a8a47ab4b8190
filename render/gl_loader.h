#pragma once
// The OpenGL entry points brownout uses, loaded through the active context
// backend's GetProcAddress. We never link libGL or libOpenGL: libOSMesa
// exports gl* too, and linking it beside glvnd's libOpenGL makes glGetString
// return NULL depending on link order (docs/model.md, Rendering).

#include <GL/glcorearb.h>

namespace brownout::render {

// X-macro list: X(Name, PFN type suffix). Adding a function here is all it
// takes to make gl.Name(...) available.
#define BROWNOUT_GL_FUNCTIONS(X)                             \
  X(ActiveTexture, ACTIVETEXTURE)                            \
  X(AttachShader, ATTACHSHADER)                              \
  X(BeginQuery, BEGINQUERY)                                  \
  X(BindBuffer, BINDBUFFER)                                  \
  X(BindFramebuffer, BINDFRAMEBUFFER)                        \
  X(BindTexture, BINDTEXTURE)                                \
  X(BindVertexArray, BINDVERTEXARRAY)                        \
  X(BlendEquation, BLENDEQUATION)                            \
  X(BlendEquationSeparate, BLENDEQUATIONSEPARATE)            \
  X(BlendFunc, BLENDFUNC)                                    \
  X(BlendFuncSeparate, BLENDFUNCSEPARATE)                    \
  X(BufferData, BUFFERDATA)                                  \
  X(BufferSubData, BUFFERSUBDATA)                            \
  X(CheckFramebufferStatus, CHECKFRAMEBUFFERSTATUS)          \
  X(Clear, CLEAR)                                            \
  X(ClearBufferfv, CLEARBUFFERFV)                            \
  X(ColorMaski, COLORMASKI)                                  \
  X(ClearColor, CLEARCOLOR)                                  \
  X(ClearDepth, CLEARDEPTH)                                  \
  X(CompileShader, COMPILESHADER)                            \
  X(CreateProgram, CREATEPROGRAM)                            \
  X(CreateShader, CREATESHADER)                              \
  X(DeleteBuffers, DELETEBUFFERS)                            \
  X(DeleteFramebuffers, DELETEFRAMEBUFFERS)                  \
  X(DeleteProgram, DELETEPROGRAM)                            \
  X(DeleteQueries, DELETEQUERIES)                            \
  X(DeleteShader, DELETESHADER)                              \
  X(DeleteTextures, DELETETEXTURES)                          \
  X(DeleteVertexArrays, DELETEVERTEXARRAYS)                  \
  X(DepthFunc, DEPTHFUNC)                                    \
  X(DepthMask, DEPTHMASK)                                    \
  X(Disable, DISABLE)                                        \
  X(Disablei, DISABLEI)                                      \
  X(DrawArrays, DRAWARRAYS)                                  \
  X(DrawArraysInstanced, DRAWARRAYSINSTANCED)                \
  X(DrawBuffers, DRAWBUFFERS)                                \
  X(DrawElements, DRAWELEMENTS)                              \
  X(Enable, ENABLE)                                          \
  X(Enablei, ENABLEI)                                        \
  X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY)        \
  X(EndQuery, ENDQUERY)                                      \
  X(Finish, FINISH)                                          \
  X(FramebufferTexture2D, FRAMEBUFFERTEXTURE2D)              \
  X(GenBuffers, GENBUFFERS)                                  \
  X(GenFramebuffers, GENFRAMEBUFFERS)                        \
  X(GenQueries, GENQUERIES)                                  \
  X(GenTextures, GENTEXTURES)                                \
  X(GenVertexArrays, GENVERTEXARRAYS)                        \
  X(GetError, GETERROR)                                      \
  X(GetIntegerv, GETINTEGERV)                                \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG)                    \
  X(GetProgramiv, GETPROGRAMIV)                              \
  X(GetQueryObjectui64v, GETQUERYOBJECTUI64V)                \
  X(GetShaderInfoLog, GETSHADERINFOLOG)                      \
  X(GetShaderiv, GETSHADERIV)                                \
  X(GetTexLevelParameteriv, GETTEXLEVELPARAMETERIV)          \
  X(GetString, GETSTRING)                                    \
  X(GetUniformLocation, GETUNIFORMLOCATION)                  \
  X(LinkProgram, LINKPROGRAM)                                \
  X(PixelStorei, PIXELSTOREI)                                \
  X(ReadBuffer, READBUFFER)                                  \
  X(ReadPixels, READPIXELS)                                  \
  X(ShaderSource, SHADERSOURCE)                              \
  X(TexImage2D, TEXIMAGE2D)                                  \
  X(TexImage2DMultisample, TEXIMAGE2DMULTISAMPLE)            \
  X(TexImage3D, TEXIMAGE3D)                                  \
  X(TexParameteri, TEXPARAMETERI)                            \
  X(Uniform1f, UNIFORM1F)                                    \
  X(Uniform1i, UNIFORM1I)                                    \
  X(Uniform2f, UNIFORM2F)                                    \
  X(Uniform3f, UNIFORM3F)                                    \
  X(Uniform4f, UNIFORM4F)                                    \
  X(UniformMatrix3fv, UNIFORMMATRIX3FV)                      \
  X(UniformMatrix4fv, UNIFORMMATRIX4FV)                      \
  X(UseProgram, USEPROGRAM)                                  \
  X(VertexAttribDivisor, VERTEXATTRIBDIVISOR)                \
  X(VertexAttribPointer, VERTEXATTRIBPOINTER)                \
  X(Scissor, SCISSOR)                                        \
  X(Viewport, VIEWPORT)

// A table of GL function pointers, one per context. Code calls gl.Clear(...)
// where it would call glClear(...).
struct Gl {
#define BROWNOUT_GL_MEMBER(name, type) PFNGL##type##PROC name = nullptr;
  BROWNOUT_GL_FUNCTIONS(BROWNOUT_GL_MEMBER)
#undef BROWNOUT_GL_MEMBER
};

using ProcAddressFn = void* (*)(const char* name);

// Loads every entry point; throws SystemError naming the first one missing.
Gl load_gl(ProcAddressFn get_proc_address);

// Throws SystemError naming `what` if glGetError reports an error.
void check_gl(const Gl& gl, const char* what);

}  // namespace brownout::render
