// Shader compile and link, with the driver's log in the error (see gl_program.h).
#include "viewer/render/gl_program.h"

#include <glad/gl.h>

#include "shaders/embedded_shaders.h"

namespace mocap::viewer {
namespace {

unsigned compile(GLenum type, std::string_view name, std::string& error) {
  const std::string_view text = shaders::source(name);
  if (text.empty()) {
    error = "shader " + std::string(name) + " is not embedded";
    return 0;
  }
  const unsigned shader = glCreateShader(type);
  const char* src = text.data();
  const GLint len = static_cast<GLint>(text.size());
  glShaderSource(shader, 1, &src, &len);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string(name) + ": " + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

unsigned link_program(std::string_view vert, std::string_view frag, std::string& error) {
  const unsigned vs = compile(GL_VERTEX_SHADER, vert, error);
  if (!vs) return 0;
  const unsigned fs = compile(GL_FRAGMENT_SHADER, frag, error);
  if (!fs) {
    glDeleteShader(vs);
    return 0;
  }
  const unsigned program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    error = std::string(vert) + "+" + std::string(frag) + ": " + log;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

}  // namespace mocap::viewer
