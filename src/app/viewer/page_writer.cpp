#include "app/viewer/page_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "app/viewer/page_template.hpp"
#include "regrip/core/error.hpp"

namespace regrip::app::viewer {

namespace {

namespace fs = std::filesystem;

std::string escapeForScript(const std::string& json) {
  std::string out;
  out.reserve(json.size() + 64);
  for (char c : json) {
    // '<' only occurs inside JSON strings, where \u003c means the same.
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string percentEncode(const std::string& s, bool keep_slash) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '_' || c == '.' || c == '~' || (keep_slash && c == '/');
    if (plain) {
      out += char(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

fs::path findChromium() {
  if (const char* env = std::getenv("REGRIP_CHROMIUM"); env && *env) return env;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream ss(path);
    std::string dir;
    while (std::getline(ss, dir, ':')) {
      const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "chromium";
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return "/usr/bin/chromium";
}

std::string tail(const fs::path& file, std::size_t max_chars) {
  std::ifstream in(file);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return s.size() > max_chars ? "..." + s.substr(s.size() - max_chars) : s;
}

/// Runs argv[0] with stdout and stderr into `log`, in its own process group;
/// kills the group after `timeout_s`. Returns the exit status, or -1 on timeout.
int runWithTimeout(const std::vector<std::string>& argv, const fs::path& log, int timeout_s) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(-pid, SIGKILL);  // helpers Chromium left behind, if any
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

fs::path siblingTempPath(const fs::path& file, const std::string& suffix) {
  // Built step by step: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string name = file.filename().string();
  name.insert(name.begin(), '.');
  name += '.';
  name += std::to_string(::getpid());
  name += suffix;
  return (file.has_parent_path() ? file.parent_path() : fs::path(".")) / name;
}

std::string renderPage(const nlohmann::json& data) {
  const std::string& shell = pageTemplate();
  const auto at = shell.find(kDataPlaceholder);
  REGRIP_CHECK(at != std::string::npos, "the viewer page shell has no data placeholder");
  std::string page;
  const std::string json = escapeForScript(data.dump());
  page.reserve(shell.size() + json.size());
  page.append(shell, 0, at);
  page += json;
  page.append(shell, at + std::char_traits<char>::length(kDataPlaceholder));
  return page;
}

void writeFileAtomic(const fs::path& file, const std::string& content) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(file.string(), "", "directory " + dir.string() + " does not exist");
  const fs::path tmp = siblingTempPath(file, ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(content.data(), std::streamsize(content.size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw InputError(file.string(), "", "cannot write");
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(file.string(), "", "cannot write: " + ec.message());
  }
}

void screenshot(const fs::path& page, const fs::path& png, const ScreenshotParams& params) {
  const fs::path chromium = findChromium();
  if (::access(chromium.c_str(), X_OK) != 0)
    throw InputError(
        chromium.string(), "--png",
        "headless Chromium not found (install Debian's chromium: scripts/install-deps; or set REGRIP_CHROMIUM)");
  char profile_template[] = "/tmp/regrip-chromium-XXXXXX";
  if (!::mkdtemp(profile_template)) throw std::runtime_error("cannot create a temporary Chromium profile");
  const fs::path profile = profile_template;
  const fs::path tmp_png = fs::absolute(siblingTempPath(png, ".tmp.png"));
  const std::string url = "file://" + percentEncode(fs::absolute(page).lexically_normal().string(), true) +
                          "#at=" + percentEncode(params.at, false);
  // The flags the machine needs (this machine has no network: no first-run work,
  // software GL) and a fresh profile each time.
  const std::vector<std::string> argv{
      chromium.string(),
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--enable-unsafe-swiftshader",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--disable-extensions",
      "--hide-scrollbars",
      "--force-device-scale-factor=1",
      "--user-data-dir=" + profile.string(),
      "--window-size=" + std::to_string(params.width) + "," + std::to_string(params.height),
      "--screenshot=" + tmp_png.string(),
      url};
  const fs::path log = profile / "chromium.log";
  const int rc = runWithTimeout(argv, log, params.timeout_s);
  const std::string output = tail(log, 1500);
  std::error_code ec;
  fs::remove_all(profile, ec);
  const bool wrote = fs::is_regular_file(tmp_png, ec) && fs::file_size(tmp_png, ec) > 0;
  if (rc != 0 || !wrote) {
    fs::remove(tmp_png, ec);
    const std::string why = rc == -1 ? "timed out after " + std::to_string(params.timeout_s) + " s"
                                     : "exited with status " + std::to_string(rc);
    // Not the user's input: the browser failed (exit status 1 from the CLI).
    throw std::runtime_error(png.string() + ": headless Chromium " + why + (wrote ? "" : ", no picture") + ":\n" +
                             output);
  }
  fs::rename(tmp_png, png, ec);
  if (ec) throw InputError(png.string(), "--png", "cannot write: " + ec.message());
}

}  // namespace regrip::app::viewer
