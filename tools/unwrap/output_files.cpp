// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The output files of the unwrap tool: their paths (with the -d defaults), the check that no
// output is the input or another output, and the staging that writes each one to a temporary
// file and renames them all at the end, so that a failed run leaves nothing half-written.

#include "tool.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

namespace unwrap {

namespace fs = std::filesystem;

Output_paths output_paths(const Command_line& cl)
{
  Output_paths p{cl.output, "", "", cl.svg, cl.png, cl.report, cl.sphere};
  if(!cl.output_dir.empty()) {
    const fs::path dir(cl.output_dir);
    const std::string stem = fs::path(cl.input).stem().string();
    const bool segmentation_only = !cl.charts.empty() && !cl.atlas;
    const bool no_map = segmentation_only || cl.eigenfunctions > 0; // --charts, --eigenfunctions
    if(p.obj.empty() && !no_map) p.obj = (dir / (stem + ".obj")).string();
    if(p.svg.empty() && !no_map) p.svg = (dir / (stem + "_uv.svg")).string();
    if(p.png.empty())
      p.png = (dir / (stem + (segmentation_only     ? "_charts.png"
                              : cl.eigenfunctions > 0 ? "_eigenfunctions.png"
                                                      : "_views.png"))).string();
    if(p.report.empty()) p.report = (dir / (stem + "_report.json")).string();
    if(p.sphere.empty() && cl.domain == "sphere") p.sphere = (dir / (stem + "_sphere.obj")).string();
  }
  if(!p.obj.empty()) {
    p.mtl = fs::path(p.obj).replace_extension(".mtl").string();
    p.texture = (fs::path(p.obj).parent_path() / "checkerboard.png").string();
  }
  return p;
}

namespace {

// true if `a` and `b` name one file: the same inode when both exist (hard and symbolic links
// included), else the same path once the links of its existing part are resolved
bool same_file(const fs::path& a, const fs::path& b)
{
  std::error_code ec;
  if(fs::equivalent(a, b, ec)) return true;
  // absolute first: weakly_canonical() leaves a relative path whose first part does not exist
  // relative, and "x.svg" would differ from "./x.svg"
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ea), ea), cb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return !ea && !eb && ca == cb;
}

// an existing file that is not a regular one: a device, a pipe (several outputs may go there)
bool is_special_file(const fs::path& p)
{
  std::error_code ec;
  const fs::file_status s = fs::status(p, ec);
  return !ec && fs::exists(s) && !fs::is_regular_file(s) && !fs::is_directory(s);
}

} // namespace

void check_output_paths(const std::string& input, const Output_paths& paths)
{
  const std::vector<std::pair<std::string, std::string>> files{
    {"the input", input},           {"the OBJ (-o)", paths.obj}, {"the MTL of the OBJ", paths.mtl},
    {"the texture of the OBJ", paths.texture}, {"the SVG (--svg)", paths.svg}, {"the PNG (--png)", paths.png},
    {"the report (--report)", paths.report == "-" ? "" : paths.report}, {"the sphere (--sphere)", paths.sphere}};
  for(std::size_t i = 0; i < files.size(); ++i)
    for(std::size_t j = i + 1; j < files.size(); ++j) {
      const auto& [what_a, a] = files[i];
      const auto& [what_b, b] = files[j];
      if(a.empty() || b.empty() || (i > 0 && is_special_file(a))) continue;
      if(same_file(a, b))
        fail(exit_usage, what_a + " '" + a + "' and " + what_b + " '" + b +
                           "' are the same file: choose another output name");
    }
}

void write_or_fail(bool ok, const std::string& path)
{
  if(!ok) fail(exit_cannot_write, "cannot write '" + path + "'");
}

Output_files::~Output_files()
{
  for(const Staged& s : staged_) {
    std::error_code ec;
    if(s.temporary != s.final_path) fs::remove(s.temporary, ec);
  }
}

std::string Output_files::stage(const std::string& final_path)
{
  std::error_code ec;
  if(fs::is_directory(final_path, ec)) fail(exit_cannot_write, "cannot write '" + final_path + "': it is a folder");
  // a device cannot be renamed onto: it is written directly, and checked when it is closed
  if(is_special_file(final_path)) return staged_.emplace_back(Staged{final_path, final_path}).temporary;
  const fs::path p(final_path);
  const fs::path temporary =
    p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(long(::getpid())));
  return staged_.emplace_back(Staged{final_path, temporary.string()}).temporary;
}

void Output_files::commit()
{
  std::string done;
  for(Staged& s : staged_) {
    if(s.temporary == s.final_path) continue;
    std::error_code ec;
    fs::rename(s.temporary, s.final_path, ec);
    if(ec)
      fail(exit_cannot_write, "cannot write '" + s.final_path + "': " + ec.message() +
                                (done.empty() ? "" : " (already written: " + done + ")"));
    done += (done.empty() ? "" : ", ") + s.final_path;
    s.temporary = s.final_path; // nothing left to remove
  }
}

} // namespace unwrap
