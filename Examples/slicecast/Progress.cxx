#include "Progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace slicecast
{

ProgressBar::ProgressBar(std::string label)
  : Label(std::move(label))
{
}

ProgressBar::~ProgressBar()
{
  this->Clear();
}

bool ProgressBar::Enabled()
{
  static const bool enabled = ::isatty(STDERR_FILENO) == 1 && !std::getenv("SLICECAST_NO_PROGRESS");
  return enabled;
}

void ProgressBar::Update(double fraction, const std::string& detail)
{
  if (!Enabled())
    return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const auto now = std::chrono::steady_clock::now();
  if (this->Drawn && fraction < 1.0 && now - this->Last < std::chrono::milliseconds(50))
    return;
  this->Last = now;
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width + 0.5);
  std::string bar(std::size_t(filled), '#');
  bar.resize(width, '.');
  // \r and erase-to-end-of-line: the bar rewrites its own line.
  std::fprintf(stderr, "\r%s [%s] %3d%% %s\033[K", this->Label.c_str(), bar.c_str(),
    static_cast<int>(fraction * 100.0 + 0.5), detail.c_str());
  std::fflush(stderr);
  this->Drawn = true;
}

void ProgressBar::Clear()
{
  if (!this->Drawn)
    return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  this->Drawn = false;
}

} // namespace slicecast
