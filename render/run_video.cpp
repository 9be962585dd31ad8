#include "render/run_video.hpp"

#include <cmath>
#include <stdexcept>

#include "render/run_recording.hpp"
#include "render/video_writer.hpp"

namespace coral::render {

VideoResult renderVideo(const std::string& run_directory, const std::string& out, const VideoRequest& request,
                        const std::string& robot_mjcf, const std::function<void(long, long)>& progress) {
  if (request.width % 2 || request.height % 2)
    throw std::runtime_error("video width and height must be even (H.264 video in yuv420p)");
  const RunRecording run = readRunRecording(run_directory);
  RenderOptions options;
  options.width = request.width, options.height = request.height;
  options.camera = request.camera;
  RunRenderer renderer(run, robot_mjcf, options);
  VideoResult result;
  result.notes = renderer.notes();
  result.start = request.start.value_or(renderer.startTime());
  const double end = std::min(request.end.value_or(renderer.endTime()), renderer.endTime());
  if (result.start < renderer.startTime() || result.start > renderer.endTime())
    throw std::runtime_error("video start " + std::to_string(result.start) + " s is outside the run (" +
                             std::to_string(renderer.startTime()) + " .. " + std::to_string(renderer.endTime()) + " s)");
  if (end <= result.start) throw std::runtime_error("the video's end must be after its start");
  result.frames = static_cast<long>(std::floor((end - result.start) * request.fps + 1e-9)) + 1;
  VideoOptions video;
  video.fps = request.fps;
  VideoWriter writer(out, request.width, request.height, video);
  std::vector<std::uint8_t> rgb;
  for (long k = 0; k < result.frames; ++k) {
    renderer.render(result.start + static_cast<double>(k) / request.fps, rgb);
    writer.write(rgb);
    if (progress) progress(k + 1, result.frames);
  }
  writer.finish();
  result.end = result.start + static_cast<double>(result.frames - 1) / request.fps;
  return result;
}

}  // namespace coral::render
