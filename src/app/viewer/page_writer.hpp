#pragma once
// Writes the viewer page (the page shell with the data embedded) and takes
// screenshots of it in headless Chromium.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace regrip::app::viewer {

/// The page with `data` embedded. `<` in the JSON is written as \u003c, so the data
/// can never close its <script> element.
std::string renderPage(const nlohmann::json& data);

/// Writes `content` to `file` atomically (temporary file in the same directory,
/// then rename): readers see the old file or the whole new one.
/// @throws InputError naming the file when it cannot be written.
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

/// A hidden temporary file next to `file`: ".<name>.<pid><suffix>".
std::filesystem::path siblingTempPath(const std::filesystem::path& file, const std::string& suffix);

struct ScreenshotParams {
  int width = 800;       ///< [px]
  int height = 600;      ///< [px]
  std::string at = "0";  ///< the page's #at=: seconds on the timeline, or "start" / "goal"
  int timeout_s = 90;    ///< Chromium is killed after this long
};

/// Screenshots `page` (an HTML file) into `png` with headless Chromium (the
/// `REGRIP_CHROMIUM` environment variable, else `chromium` on PATH, else
/// /usr/bin/chromium), a fresh temporary profile and no network.
/// @throws InputError when Chromium is missing; std::runtime_error when it fails or
/// writes no picture (its output is in the message).
void screenshot(const std::filesystem::path& page, const std::filesystem::path& png, const ScreenshotParams& params);

}  // namespace regrip::app::viewer
