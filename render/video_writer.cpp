#include "render/video_writer.hpp"

#include <stdexcept>

namespace coral::render {
namespace {

std::vector<std::string> rawInput(int width, int height, double fps) {
  return {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pixel_format", "rgb24",
          "-video_size", std::to_string(width) + "x" + std::to_string(height), "-framerate", std::to_string(fps),
          "-i", "pipe:0"};
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, VideoOptions options)
    : frame_bytes_(static_cast<std::size_t>(width) * height * 3) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw std::runtime_error("video size " + std::to_string(width) + "x" + std::to_string(height) +
                             " must be positive and even (H.264, yuv420p)");
  if (!(options.fps > 0.0 && options.fps <= 240.0)) throw std::runtime_error("frame rate must be in (0, 240] fps");
  std::vector<std::string> argv = rawInput(width, height, options.fps);
  for (const std::string& a : {std::string("-c:v"), std::string("libx264"), std::string("-preset"), options.preset,
                               std::string("-crf"), std::to_string(options.crf), std::string("-pix_fmt"),
                               std::string("yuv420p"), std::string("-threads"), std::to_string(options.threads),
                               std::string("-movflags"), std::string("+faststart"), std::string("-f"),
                               std::string("mp4"), path})
    argv.push_back(a);
  ffmpeg_ = std::make_unique<PipeProcess>(argv);
}

void VideoWriter::write(const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != frame_bytes_) throw std::runtime_error("frame of the wrong size for the video");
  ffmpeg_->write(rgb.data(), rgb.size());
}

void VideoWriter::finish() { ffmpeg_->finish(); }

void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3) throw std::runtime_error("image of the wrong size");
  std::vector<std::string> argv = rawInput(width, height, 1.0);
  for (const char* a : {"-frames:v", "1", "-f", "image2", "-c:v", "png"}) argv.push_back(a);
  argv.push_back(path);
  PipeProcess ffmpeg(argv);
  ffmpeg.write(rgb.data(), rgb.size());
  ffmpeg.finish();
}

}  // namespace coral::render
