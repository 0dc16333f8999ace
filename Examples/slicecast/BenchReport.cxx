#include "BenchReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>

namespace slicecast
{

nlohmann::ordered_json CountersJson(
  const FrameCounters& counters, const std::vector<std::string>& fields)
{
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const FrameCounters::Field& f : FrameCounters::Fields)
    if (fields.empty() || std::find(fields.begin(), fields.end(), f.Name) != fields.end())
      json[f.Name] = counters.*f.Member;
  return json;
}

nlohmann::ordered_json RowJson(
  const BenchRow& r, int views, int rounds, const std::string& projection)
{
  // NaN quality (no compared view) is written as null, as nlohmann writes any NaN.
  return { { "case", r.Case }, { "volume", r.Volume }, { "image", r.Image },
    { "renderer", r.Renderer }, { "threads", r.Threads }, { "median_ms", r.MedianMs },
    { "views", views }, { "projection", projection }, { "rounds", rounds }, { "psnr", r.PSNR },
    { "view_psnr", r.ViewPSNR }, { "ssim", r.SSIM }, { "counters", r.Counters } };
}

bool ReadBenchRun(std::istream& in, BenchRun& run, std::string& error)
{
  run = BenchRun();
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    if (line.empty())
      continue;
    try
    {
      const nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
      auto quality = [&](const char* key) {
        return j.at(key).is_null() ? std::nan("") : j.at(key).get<double>();
      };
      BenchRow r;
      r.Case = j.at("case").get<std::string>();
      r.Volume = j.at("volume").get<std::string>();
      r.Image = j.at("image").get<std::string>();
      r.Renderer = j.at("renderer").get<std::string>();
      r.Threads = j.at("threads").get<int>();
      r.MedianMs = j.at("median_ms").get<double>();
      r.PSNR = quality("psnr");
      r.SSIM = quality("ssim");
      for (const nlohmann::ordered_json& v : j.at("view_psnr"))
        r.ViewPSNR.push_back(v.is_null() ? std::nan("") : v.get<double>());
      r.Counters = j.at("counters");
      if (run.Rows.empty())
        run.Orbit = std::to_string(j.at("views").get<int>()) + " " +
          j.at("projection").get<std::string>() + " views";
      if (std::find(run.Threads.begin(), run.Threads.end(), r.Threads) == run.Threads.end())
        run.Threads.push_back(r.Threads);
      if (std::find(run.Renderers.begin(), run.Renderers.end(), r.Renderer) == run.Renderers.end())
        run.Renderers.push_back(r.Renderer);
      run.Rows.push_back(std::move(r));
    }
    catch (const nlohmann::json::exception& e)
    {
      error = "line " + std::to_string(number) + ": " + e.what();
      return false;
    }
  }
  return true;
}

const std::vector<std::string>& QualityLadder()
{
  static const std::vector<std::string> ladder = { "slicecast-slices", "slicecast-pi-slices",
    "slicecast-nogl", "slicecast-pi", "slicecast-sd0.5", "slicecast-sd0.25", "slicecast-sd3",
    "slicecast-sd4" };
  return ladder;
}

const BenchRow* QualityMatched(const std::vector<BenchRow>& rows, const BenchRow& fixed)
{
  if (fixed.ViewPSNR.empty())
    return nullptr;
  const BenchRow* fastest = nullptr;
  for (const std::string& name : QualityLadder())
    for (const BenchRow& r : rows)
    {
      if (r.Case != fixed.Case || r.Image != fixed.Image || r.Threads != fixed.Threads ||
        r.Renderer != name || r.ViewPSNR.size() != fixed.ViewPSNR.size())
        continue;
      bool every = r.PSNR >= fixed.PSNR;
      for (std::size_t v = 0; v < r.ViewPSNR.size(); ++v)
        every = every && r.ViewPSNR[v] >= fixed.ViewPSNR[v] - 0.5;
      if (every && (!fastest || r.MedianMs < fastest->MedianMs))
        fastest = &r;
    }
  return fastest;
}

void WriteBenchTable(const std::string& path, const std::vector<BenchRow>& rows,
  const std::vector<int>& threads, const std::string& orbit)
{
  // The paper's layout: one row per case and image size, per thread count.
  std::ofstream md(path);
  auto find = [&](const std::string& c, const std::string& img, const std::string& r,
                int t) -> const BenchRow* {
    for (const BenchRow& row : rows)
      if (row.Case == c && row.Image == img && row.Renderer == r && row.Threads == t)
        return &row;
    return nullptr;
  };
  for (int t : threads)
  {
    md << "\n### " << t << " thread" << (t > 1 ? "s" : "") << " (median ms per frame over " << orbit
       << "; PSNR in dB against the reference)\n\n";
    md << "| data | volume | image | octree-3D | SliceCast | speed-up | SliceCast no GL | fixed "
          "point | speed-up "
          "| SliceCast mid-slices | speed-up | VolPack dynamic | VolPack classified | PSNR "
          "SliceCast | PSNR no GL "
          "| PSNR mid-slices | PSNR fixed point | PSNR octree-3D | PSNR VolPack |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::map<std::string, bool> seen;
    for (const BenchRow& row : rows)
    {
      const std::string key = row.Case + row.Image;
      if (seen[key])
        continue;
      seen[key] = true;
      const BenchRow *ours = find(row.Case, row.Image, "slicecast", t),
                     *nogl = find(row.Case, row.Image, "slicecast-nogl", t),
                     *mid = find(row.Case, row.Image, "slicecast-mid", t),
                     *fixed = find(row.Case, row.Image, "fixedpoint", t),
                     *oct = find(row.Case, row.Image, "octree3d", t),
                     *vd = find(row.Case, row.Image, "volpack-dynamic", 1),
                     *vc = find(row.Case, row.Image, "volpack-classified", 1);
      auto number = [](bool known, const char* format, double value) {
        char text[32] = "-";
        if (known)
          std::snprintf(text, sizeof text, format, value);
        return std::string(text);
      };
      auto ms = [&](const BenchRow* r) { return number(r, "%.1f", r ? r->MedianMs : 0.0); };
      auto ratio = [&](const BenchRow* a, const BenchRow* b) {
        return number(a && b && b->MedianMs > 0.0, "%.2f",
          a && b && b->MedianMs > 0.0 ? a->MedianMs / b->MedianMs : 0.0);
      };
      auto db = [&](const BenchRow* r) {
        return number(r && !std::isnan(r->PSNR), "%.1f", r ? r->PSNR : 0.0);
      };
      md << "| " << row.Case << " | " << row.Volume << " | " << row.Image << " | " << ms(oct)
         << " | " << ms(ours) << " | " << ratio(oct, ours) << " | " << ms(nogl) << " | "
         << ms(fixed) << " | " << ratio(fixed, ours) << " | " << ms(mid) << " | "
         << ratio(fixed, mid) << " | " << ms(vd) << " | " << ms(vc) << " | " << db(ours) << " | "
         << db(nogl) << " | " << db(mid) << " | " << db(fixed) << " | " << db(oct) << " | "
         << db(vd) << " |\n";
    }
  }

  WriteQualityMatchedTable(md, rows, threads, orbit);
  WriteSamplingFloorTable(md, rows, threads);
}

void WriteQualityMatchedTable(std::ostream& out, const std::vector<BenchRow>& rows,
  const std::vector<int>& threads, const std::string& orbit)
{
  out << "\n### Quality-matched speed-up\n\nSliceCast (RenderImage) at the fastest of its "
         "settings (one sample per slice, or SampleDistance 1, 0.5, 0.25, 3 or 4 world units, "
         "the last two sampling every k-th slice where the rays cross the slices closer than "
         "half of it; one sample per slice and SampleDistance 1 also pre-integrated) whose PSNR "
         "against the reference is "
         "at least the fixed-point mapper's on average and no more than 0.5 dB below it on any "
         "compared view, against the fixed-point mapper at its defaults (median ms per frame over "
      << orbit << ").\n\n";
  out << "| data | image | threads | fixed point ms | PSNR | SliceCast settings | ms | PSNR | "
         "speed-up |\n";
  out << "|---|---|---|---|---|---|---|---|---|\n";
  for (int t : threads)
    for (const BenchRow& fixed : rows)
    {
      if (fixed.Renderer != "fixedpoint" || fixed.Threads != t || fixed.ViewPSNR.empty())
        continue;
      char line[256];
      const BenchRow* ours = QualityMatched(rows, fixed);
      if (ours)
        std::snprintf(line, sizeof line,
          "| %s | %s | %d | %.1f | %.1f | %s | %.1f | %.1f | %.2f |\n", fixed.Case.c_str(),
          fixed.Image.c_str(), t, fixed.MedianMs, fixed.PSNR, ours->Renderer.c_str(),
          ours->MedianMs, ours->PSNR, fixed.MedianMs / ours->MedianMs);
      else
        std::snprintf(line, sizeof line,
          "| %s | %s | %d | %.1f | %.1f | none matched | - | - | - |\n", fixed.Case.c_str(),
          fixed.Image.c_str(), t, fixed.MedianMs, fixed.PSNR);
      out << line;
    }
}

void WriteSamplingFloorTable(
  std::ostream& out, const std::vector<BenchRow>& rows, const std::vector<int>& threads)
{
  out << "\n### What five times asks\n\nThe fixed-point mapper's time over five against "
         "SliceCast's cheapest sampling, one sample per slice (the floor: the time over the "
         "budget; above 1, one sample per slice is already too slow), with that sampling's PSNR "
         "against the reference; and a regular lattice of samples 1 world unit apart along every "
         "ray (octree-3D's, the fixed-point mapper's default step), its PSNR and its samples over "
         "SliceCast's at SampleDistance 1 (counters of the first view). Octree-3D has no "
         "shading or gradient opacity: on cases that have them its PSNR is not the "
         "lattice's.\n\n";
  out << "| data | image | threads | fixed point ms | PSNR | budget ms | one sample per slice ms "
         "| floor over budget | PSNR | lattice PSNR | lattice samples over SampleDistance 1's "
         "|\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto find = [&](const BenchRow& like, const char* renderer) -> const BenchRow* {
    for (const BenchRow& r : rows)
      if (r.Case == like.Case && r.Image == like.Image && r.Threads == like.Threads &&
        r.Renderer == renderer)
        return &r;
    return nullptr;
  };
  auto text = [](bool known, const char* format, double value) {
    char t[32] = "-";
    if (known && std::isfinite(value))
      std::snprintf(t, sizeof t, format, value);
    return std::string(t);
  };
  auto samples = [](const BenchRow* r) {
    return r && r->Counters.is_object() && r->Counters.contains("samples")
      ? r->Counters.at("samples").get<double>()
      : 0.0;
  };
  for (int t : threads)
    for (const BenchRow& fixed : rows)
    {
      if (fixed.Renderer != "fixedpoint" || fixed.Threads != t)
        continue;
      const double budget = fixed.MedianMs / 5.0;
      const BenchRow *slices = find(fixed, "slicecast-slices"), *lattice = find(fixed, "octree3d"),
                     *nogl = find(fixed, "slicecast-nogl");
      const double ours = samples(nogl), theirs = samples(lattice);
      out << "| " << fixed.Case << " | " << fixed.Image << " | " << t << " | "
          << text(true, "%.1f", fixed.MedianMs) << " | " << text(true, "%.1f", fixed.PSNR) << " | "
          << text(true, "%.1f", budget) << " | "
          << text(slices, "%.1f", slices ? slices->MedianMs : 0.0) << " | "
          << text(slices && budget > 0.0, "%.2f", slices ? slices->MedianMs / budget : 0.0) << " | "
          << text(slices, "%.1f", slices ? slices->PSNR : 0.0) << " | "
          << text(lattice, "%.1f", lattice ? lattice->PSNR : 0.0) << " | "
          << text(ours > 0.0 && theirs > 0.0, "%.2f", ours > 0.0 ? theirs / ours : 0.0) << " |\n";
    }
}

void WriteBenchSVG(const std::string& path, const std::vector<BenchRow>& rows,
  const std::vector<std::string>& renderers)
{
  const char* palette[] = { "#1f77b4", "#17becf", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd",
    "#8c564b", "#7f7f7f" };
  auto colours = [&](std::size_t k) { return palette[k % (sizeof palette / sizeof palette[0])]; };
  std::vector<std::string> groups;
  for (const BenchRow& r : rows)
  {
    const std::string g = r.Case + " " + r.Image + " " + std::to_string(r.Threads) + "t";
    if (std::find(groups.begin(), groups.end(), g) == groups.end())
      groups.push_back(g);
  }
  double maxMs = 1.0;
  for (const BenchRow& r : rows)
    maxMs = std::max(maxMs, r.MedianMs);
  const double logMax = std::ceil(std::log10(maxMs)),
               logMin = std::floor(std::log10(std::max(1.0, maxMs / 1e4)));
  const int bar = 8, groupWidth = bar * int(renderers.size()) + 12, left = 60, top = 30,
            height = 300;
  const int width = left + groupWidth * int(groups.size()) + 20;
  std::ofstream svg(path);
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << std::max(width, 700) << "' height='"
      << top + height + 420
      << "' font-family='sans-serif' font-size='10'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n";
  svg << "<text x='" << left
      << "' y='18' font-size='13'>median ms per frame (log scale), by case, image size and "
         "threads</text>\n";
  auto y = [&](double ms) {
    return top + height - (std::log10(std::max(ms, 1.0)) - logMin) / (logMax - logMin) * height;
  };
  for (double e = logMin; e <= logMax; ++e)
    svg << "<line x1='" << left << "' x2='" << width - 10 << "' y1='" << y(std::pow(10, e))
        << "' y2='" << y(std::pow(10, e)) << "' stroke='#ddd'/><text x='5' y='"
        << y(std::pow(10, e)) + 3 << "'>" << std::pow(10, e) << " ms</text>\n";
  for (std::size_t g = 0; g < groups.size(); ++g)
  {
    const int x0 = left + int(g) * groupWidth;
    for (std::size_t k = 0; k < renderers.size(); ++k)
      for (const BenchRow& r : rows)
        if (r.Case + " " + r.Image + " " + std::to_string(r.Threads) + "t" == groups[g] &&
          r.Renderer == renderers[k])
          svg << "<rect x='" << x0 + int(k) * bar << "' y='" << y(r.MedianMs) << "' width='"
              << bar - 1 << "' height='" << top + height - y(r.MedianMs) << "' fill='" << colours(k)
              << "'/>\n";
    svg << "<text transform='translate(" << x0 + 4 << "," << top + height + 8 << ") rotate(60)'>"
        << groups[g] << "</text>\n";
  }
  for (std::size_t k = 0; k < renderers.size(); ++k)
    svg << "<rect x='" << left + int(k) * 110 << "' y='" << top + height + 112
        << "' width='10' height='10' fill='" << colours(k) << "'/><text x='"
        << left + int(k) * 110 + 14 << "' y='" << top + height + 121 << "'>" << renderers[k]
        << "</text>\n";
  // Speed against quality.
  const int py = top + height + 130, ph = 250, pw = 500;
  double minDb = 60, maxDb = 10;
  for (const BenchRow& r : rows)
    if (r.PSNR > 0 && std::isfinite(r.PSNR))
    {
      minDb = std::min(minDb, r.PSNR);
      maxDb = std::max(maxDb, r.PSNR);
    }
  minDb = std::floor(minDb) - 1;
  maxDb = std::ceil(maxDb) + 1;
  svg << "<text x='" << left << "' y='" << py - 8
      << "' font-size='13'>PSNR against the reference (dB) vs median ms per frame (log)</text>\n";
  svg << "<rect x='" << left << "' y='" << py << "' width='" << pw << "' height='" << ph
      << "' fill='none' stroke='#999'/>\n";
  for (const BenchRow& r : rows)
  {
    if (!(r.PSNR > 0) || !std::isfinite(r.PSNR))
      continue;
    const std::size_t k =
      std::find(renderers.begin(), renderers.end(), r.Renderer) - renderers.begin();
    const double px =
      left + (std::log10(std::max(r.MedianMs, 1.0)) - logMin) / (logMax - logMin) * pw;
    const double pyy = py + ph - (r.PSNR - minDb) / (maxDb - minDb) * ph;
    svg << "<circle cx='" << px << "' cy='" << pyy << "' r='3' fill='" << colours(k) << "'/>\n";
  }
  svg << "<text x='" << left << "' y='" << py + ph + 14 << "'>" << std::pow(10, logMin)
      << " ms</text><text x='" << left + pw - 40 << "' y='" << py + ph + 14 << "'>"
      << std::pow(10, logMax) << " ms</text>\n";
  svg << "<text x='5' y='" << py + 10 << "'>" << maxDb << " dB</text><text x='5' y='" << py + ph
      << "'>" << minDb << " dB</text>\n";
  svg << "</svg>\n";
}

} // namespace slicecast
