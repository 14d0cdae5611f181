// A lit quad in your own shader with lightpack's LightManager and GLSL include, headless.
// Usage: embed OUT.png
#include <lightpack/gl/context.hpp>
#include <lightpack/gl/light_uniforms.hpp>
#include <lightpack/gl/objects.hpp>
#include <lightpack/gl/program.hpp>
#include <lightpack/image_io.hpp>
#include <lightpack/light_manager.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: embed OUT.png\n");
    return 2;
  }
  try {
    auto context = lightpack::gl::createHeadlessContext();

    lightpack::LightManager lights;  // MAX_LIGHTS = 8
    lights.add(lightpack::Light::point({-1, 0.6f, 0}).withColor({1, 0.2f, 0.1f}).withAttenuation(1, 0, 2));
    lights.add(lightpack::Light::spot({1, 2, 0}, {0, -1, 0}).withColor({0.2f, 0.4f, 1})
                   .withOuterAngle(25).withInnerAngle(15));

    lightpack::gl::ShaderLibrary library = lightpack::gl::ShaderLibrary::withBuiltins();
    library.addFile(EMBED_SHADER_DIR "/quad.vert");
    library.addFile(EMBED_SHADER_DIR "/quad.frag");
    lightpack::gl::Program program({"quad.vert", "quad.frag", lightpack::gl::lightDefines(lights), &library});

    const glm::vec3 eye{0, 5, 0.01f};
    const glm::mat4 viewProj = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 20.0f) *
                               glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
    program.setUniform("viewProj", viewProj);
    program.setUniform("eye", eye);
    lightpack::gl::setLightUniforms(lights, program);
    program.updateUniforms();

    lightpack::gl::Framebuffer target({256, 256});
    lightpack::gl::VertexArray vao;
    target.bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    vao.bind();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);

    lightpack::writeImage(argv[1], target.readImage());  // top row first, as image files are
    std::printf("wrote %s\n", argv[1]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed: %s\n", e.what());
    return 1;
  }
}
