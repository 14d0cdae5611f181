#include "lightpack/gl/presenter.hpp"

#include <algorithm>

namespace lightpack::gl {

namespace {
Program& compiled(std::optional<Program>& program, std::vector<std::pair<std::string, std::string>> defines) {
  // The ramp variant samples no image, the plain average maps nothing: their `image` and
  // `exposure` uniforms are optimized out, on purpose.
  const bool warnUnused = defines.empty() || (defines.front().first != "LP_HEAT_RAMP" && defines.back().first != "LP_RAW_AVERAGE");
  if (!program) program.emplace(ProgramSources{"present.vert", "present.frag", std::move(defines), nullptr, warnUnused});
  return *program;
}
}  // namespace

void ImagePresenter::drawImage(GLuint texture, glm::ivec4 rect, float exposureEV, ToneMapper mapper) {
  Program& program = compiled(image_, {});
  program.setUniform("exposure", exposureEV);
  program.setUniform("toneMapper", static_cast<int>(mapper));  // the order of lp_toneMap's mappers
  draw(program, texture, rect);
}

void ImagePresenter::drawMapped(GLuint texture, glm::ivec4 rect, float exposureEV, ToneMapper mapper) {
  Program& program = compiled(mapped_, {{"LP_LINEAR_OUTPUT", "1"}});
  program.setUniform("exposure", exposureEV);
  program.setUniform("toneMapper", static_cast<int>(mapper));
  draw(program, texture, rect);
}

void ImagePresenter::drawHeatMap(GLuint counts, glm::ivec4 rect, float maxCount, bool linear) {
  Program& program = linear ? compiled(linearHeatMap_, {{"LP_HEAT_MAP", "1"}, {"LP_LINEAR_OUTPUT", "1"}})
                            : compiled(heatMap_, {{"LP_HEAT_MAP", "1"}});
  program.setUniform("heatMax", maxCount);
  draw(program, counts, rect);
}

void ImagePresenter::drawHeatMapRamp(glm::ivec4 rect, float maxCount, bool linear) {
  Program& program = linear ? compiled(linearRamp_, {{"LP_HEAT_RAMP", "1"}, {"LP_LINEAR_OUTPUT", "1"}})
                            : compiled(ramp_, {{"LP_HEAT_RAMP", "1"}});
  program.setUniform("heatMax", maxCount);
  draw(program, 0, rect);
}

void ImagePresenter::resolveForDisplay(const MultisampleTarget& source, glm::ivec4 rect, float exposureEV,
                                       ToneMapper mapper, bool linearOutput) {
  Program& program = linearOutput ? compiled(displayLinear_, {{"LP_MULTISAMPLE", "1"}, {"LP_LINEAR_OUTPUT", "1"}})
                                  : compiled(display_, {{"LP_MULTISAMPLE", "1"}});
  program.setUniform("exposure", exposureEV);
  program.setUniform("toneMapper", static_cast<int>(mapper));
  drawSamples(program, source, rect);
}

void ImagePresenter::resolveLinear(const MultisampleTarget& source, glm::ivec4 rect) {
  drawSamples(compiled(average_, {{"LP_MULTISAMPLE", "1"}, {"LP_RAW_AVERAGE", "1"}}), source, rect);
}

void ImagePresenter::drawSamples(Program& program, const MultisampleTarget& source, glm::ivec4 rect) {
  program.setUniform("samples", source.samples());
  draw(program, source.colorTexture(), rect, GL_TEXTURE_2D_MULTISAMPLE);
}

void ImagePresenter::draw(Program& program, GLuint texture, glm::ivec4 rect, GLenum target) {
  glViewport(rect.x, rect.y, std::max(rect.z, 1), std::max(rect.w, 1));
  glDisable(GL_DEPTH_TEST);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(target, texture);
  program.setUniform("image", 0);
  program.updateUniforms();
  empty_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(target, 0);
  glUseProgram(0);
}

}  // namespace lightpack::gl
