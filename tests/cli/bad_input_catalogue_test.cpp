// The bad-input catalogue: generated bad or edge inputs for every command, each run in a
// folder of its own and sorted into the outcomes a hostile new user would see. A bad
// input must exit 2 with one line naming the problem, write nothing (no new file, no
// temporary, an existing output untouched, the inputs untouched); a valid edge input
// must be accepted and give the right answer. The test prints the count per outcome and
// fails on any outcome but those two. SHELLMAPS_CATALOGUE_EXE runs it against another
// shellmap binary (e.g. an older build, for before/after counts).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "support/catalogue_files.h"
#include "support/run_command.h"
#include "support/test_paths.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
using shellmaps::test::slurp;
namespace fs = std::filesystem;
namespace cat = shellmaps::test::catalogue;

std::string exe() {
  const char* other = std::getenv("SHELLMAPS_CATALOGUE_EXE");
  return other && *other ? other : SHELLMAP_EXE;
}

struct Case {
  std::string name;
  std::function<void(const fs::path& dir)> setup;  // writes the case's files
  std::string args;       // after "shellmap "; "@" stands for the case's folder
  int exit = 2;           // 2: a bad input; 0: a valid one; -1: killed by a signal (the test sends it)
  std::string expect;     // exit 2: a piece of the one-line message; exit 0: a piece of stdout
  std::string env;        // "VAR=value " put before the command
  std::string written;    // exit 0: the one existing file the command may replace
  // exit 0: a check of what the command wrote ("" when right, else what is wrong)
  std::function<std::string(const fs::path& dir)> verify = nullptr;
};

enum Outcome { kRefusedCleanly, kAccepted, kCrashed, kHung, kPartial, kWrong, kValidRefused, kDump, kUnclear };
const char* const kOutcomeNames[] = {"refused cleanly",       "valid and accepted", "crashed (signal)",
                                     "hung past 120 s",       "partial file / output or input changed",
                                     "silently wrong (exit 0)", "valid input wrongly refused",
                                     "multi-line dump or exit 1", "unclear message"};

std::string replace_at(std::string s, const std::string& dir) {
  for (size_t p = s.find('@'); p != std::string::npos; p = s.find('@', p + dir.size())) s.replace(p, 1, dir);
  return s;
}

// Every file below `dir` with its content (symbolic links as "-> target").
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = e.path().lexically_relative(dir).string();
    if (fs::is_symlink(e.symlink_status())) files[rel] = "-> " + fs::read_symlink(e.path()).string();
    else if (e.is_regular_file()) files[rel] = slurp(e.path());
  }
  return files;
}

bool has_temporary(const std::map<std::string, std::string>& files) {
  for (const auto& [name, content] : files)
    if (name.find(".tmp-") != std::string::npos) return true;
  return false;
}

Outcome judge(const Case& c, const fs::path& dir, std::string& why) {
  const auto before = snapshot(dir);
  const std::string cmd = c.env + "timeout 120 " + exe() + " " + replace_at(c.args, dir.string());
  const auto r = run_command(cmd, dir);
  const auto after = snapshot(dir);
  why = "exit " + std::to_string(r.exit_code) + ": " + r.err.substr(0, 300);
  if (r.exit_code == 124) return kHung;
  if (c.exit == -1) {  // the command is killed on purpose: nothing may be left behind
    if (after != before) return kPartial;
    return r.exit_code == -1 || r.exit_code == 128 + 15 ? kRefusedCleanly : kWrong;
  }
  if (r.exit_code == -1 || r.exit_code >= 128) return kCrashed;
  if (has_temporary(after)) return kPartial;
  if (c.exit == 0) {
    if (r.exit_code != 0) return kValidRefused;
    for (const auto& [name, content] : before)  // inputs stay as they were
      if (name != c.written && (!after.count(name) || after.at(name) != content)) return kPartial;
    if (r.out.find(c.expect) == std::string::npos && r.err.find(c.expect) == std::string::npos) {
      why += " | stdout: " + r.out.substr(0, 300);
      return kWrong;
    }
    if (c.verify) {
      const std::string wrong = c.verify(dir);
      if (!wrong.empty()) {
        why += " | " + wrong;
        return kWrong;
      }
    }
    return kAccepted;
  }
  if (r.exit_code == 0) return kWrong;
  if (after != before) return kPartial;
  if (r.exit_code != 2 || std::count(r.err.begin(), r.err.end(), '\n') != 1) return kDump;
  if (r.err.find(replace_at(c.expect, dir.string())) == std::string::npos) return kUnclear;
  return kRefusedCleanly;
}

// A one-tet shell in ASCII with the given connectivity (VTK's reader keeps any index).
std::string ascii_tet_vtu(const std::string& connectivity, const std::string& corners = "0 0 0 1 0 0 0 1 0 0 0 1") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<Points><DataArray type=\"Float64\" "
         "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + connectivity + "</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n</Cells>\n<CellData><DataArray "
         "type=\"Float64\" Name=\"TextureCorners\" NumberOfComponents=\"12\" format=\"ascii\">" + corners +
         "</DataArray></CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

// A 2x2x2-point image over the unit tile with the given extent (both WholeExtent and the
// piece's) and ASCII point scalars.
std::string ascii_vti(const std::string& extent, const std::string& values) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<ImageData WholeExtent=\"" + extent + "\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"" + extent +
         "\">\n<PointData Scalars=\"s\"><DataArray type=\"Float32\" Name=\"s\" format=\"ascii\">" + values +
         "</DataArray></PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
}

// An octahedron whose 6 vertices are OBJ vertices 1, 2, 4, 5, 6, 7 (0-based; 0 and 3 unused).
std::string octahedron_with_unused_vertices() {
  return "v 5 5 5\nv 1 0 0\nv -1 0 0\nv 7 7 7\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
         "f 2 5 7\nf 5 3 7\nf 3 6 7\nf 6 2 7\nf 5 2 8\nf 3 5 8\nf 6 3 8\nf 2 6 8\n";
}

// The shell of octahedron_with_unused_vertices: every point's BaseVertexId is the OBJ vertex
// its base point sits on (0-based), recomputed from the OBJ's own coordinates.
std::string base_vertex_ids_are_input_ids(const fs::path& dir) {
  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName((dir / "s.vtu").c_str());
  r->Update();
  vtkUnstructuredGrid* g = r->GetOutput();
  vtkDataArray* id = g->GetPointData()->GetArray("BaseVertexId");
  vtkDataArray* layer = g->GetPointData()->GetArray("Layer");
  if (!id || !layer || g->GetNumberOfPoints() != 12) return "no BaseVertexId / Layer or not 12 points";
  const double obj[8][3] = {{5, 5, 5}, {1, 0, 0}, {-1, 0, 0}, {7, 7, 7}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::set<int> seen;
  for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p) {
    const int v = static_cast<int>(id->GetTuple1(p));
    if (v < 0 || v > 7 || v == 0 || v == 3) return "BaseVertexId " + std::to_string(v) + " is no used OBJ vertex";
    if (layer->GetTuple1(p) != 0) continue;
    seen.insert(v);
    double x[3];
    g->GetPoint(p, x);
    for (int c = 0; c < 3; ++c)
      if (x[c] != obj[v][c]) return "base point " + std::to_string(p) + " is not on OBJ vertex " + std::to_string(v);
  }
  return seen.size() == 6 ? "" : "the base points do not cover the 6 used OBJ vertices";
}

std::vector<Case> catalogue(const fs::path& base) {
  auto copy = [base](std::initializer_list<const char*> names) {
    return [base, names](const fs::path& dir) {
      for (const char* n : names) fs::copy_file(base / n, dir / n);
    };
  };
  auto with = [copy](std::initializer_list<const char*> names, std::function<void(const fs::path&)> more) {
    auto c = copy(names);
    return [c, more](const fs::path& dir) {
      c(dir);
      more(dir);
    };
  };
  auto text = [](const char* name, std::string content) {
    return [name, content](const fs::path& dir) { std::ofstream(dir / name, std::ios::binary) << content; };
  };
  const std::string ico_ply = slurp(base / "ico.ply"), ico_off = slurp(base / "ico.off");
  const std::string shell = slurp(base / "shell.vtu");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  std::vector<Case> cases = {
      // Crashes: header counts and indices VTK's readers trust.
      {"ply_fewer_vertices_than_used", text("bad.ply", cat::replace_once(ico_ply, "element vertex 642", "element vertex 542")),
       "info @/bad.ply", 2, "out of range"},
      {"ply_fewer_vertices_generate", text("bad.ply", cat::replace_once(ico_ply, "element vertex 642", "element vertex 542")),
       "generate @/bad.ply -o @/s.vtu --method normal -q", 2, "out of range"},
      {"vtu_huge_point_count_stretch", text("huge.vtu", cat::replace_once(shell, "NumberOfPoints=\"1284\"", "NumberOfPoints=\"4000000000\"")),
       "stretch @/huge.vtu", 2, "NumberOfPoints"},
      {"vtu_huge_point_count_check", text("huge.vtu", cat::replace_once(shell, "NumberOfPoints=\"1284\"", "NumberOfPoints=\"4000000000\"")),
       "check @/huge.vtu", 2, "NumberOfPoints"},
      {"vtu_huge_point_count_optimize", text("huge.vtu", cat::replace_once(shell, "NumberOfPoints=\"1284\"", "NumberOfPoints=\"4000000000\"")),
       "optimize @/huge.vtu -o @/o.vtu", 2, "NumberOfPoints"},
      {"vtp_huge_point_count_height_array", text("huge.vtp", cat::replace_once(slurp(base / "ico.vtp"), "NumberOfPoints=\"642\"", "NumberOfPoints=\"4000000000\"")),
       "generate @/huge.vtp -o @/s.vtu --height-array h", 2, "NumberOfPoints"},
      // Hangs and memory: a layer count that cannot fit is refused before anything is allocated.
      {"thousand_layers_poisson", copy({"ico.obj"}), "generate @/ico.obj -o @/s.vtu --layers 1000 --method poisson", 2,
       "at most"},
      {"thousand_layers_barrier", copy({"ico.obj"}), "generate @/ico.obj -o @/s.vtu --layers 1000", 2, "GB are available"},
      // Data loss: an output that is an input, not a regular file, or one of several.
      {"generate_offset_surface_is_the_input", copy({"ico.vtp"}), "generate @/ico.vtp -o @/s.vtu --offset-surface @/ico.vtp -q", 2, "also an input"},
      {"atlas_output_is_the_input", copy({"ico.obj"}), "atlas @/ico.obj -o @/ico.obj", 2, "also an input"},
      {"optimize_output_is_the_input", copy({"shell.vtu"}), "optimize @/shell.vtu -o @/shell.vtu", 2, "also an input"},
      {"map_output_is_the_texture", copy({"shell.vtu", "ico.vtp"}), "map @/shell.vtu @/ico.vtp -o @/ico.vtp", 2, "also an input"},
      {"output_is_a_hard_link_to_the_input", with({"shell.vtu"}, [](const fs::path& d) { fs::create_hard_link(d / "shell.vtu", d / "same.vtu"); }),
       "stretch @/shell.vtu -o @/same.vtu", 2, "also an input"},
      {"histogram_onto_a_symlink_to_stdout", with({"shell.vtu"}, [](const fs::path& d) { fs::create_symlink("/dev/null", d / "h.csv"); }),
       "stretch @/shell.vtu --histogram @/h.csv", 2, "not a regular file"},
      {"output_onto_a_folder", with({"shell.vtu"}, [](const fs::path& d) { fs::create_directory(d / "x.vtu"); }),
       "stretch @/shell.vtu -o @/x.vtu", 2, "is a folder"},
      {"second_output_bad_extension", with({"ico.obj"}, [](const fs::path& d) { std::ofstream(d / "prev.vtu") << "previous"; }),
       "generate @/ico.obj -o @/prev.vtu --offset-surface @/off.xyz --method normal -q", 2, "'.xyz'"},
      {"second_output_missing_folder", with({"ico.obj"}, [](const fs::path& d) { std::ofstream(d / "prev.vtu") << "previous"; }),
       "generate @/ico.obj -o @/prev.vtu --offset-surface @/nodir/off.vtp --method normal -q", 2, "'@/nodir' does not exist"},
      {"histogram_then_missing_folder", copy({"shell.vtu"}), "stretch @/shell.vtu --histogram @/h.csv -o @/nodir/x.vtu", 2, "does not exist"},
      {"output_under_a_regular_file", with({"shell.vtu"}, [](const fs::path& d) { std::ofstream(d / "f") << "x"; }),
       "check @/shell.vtu -o @/f/x.vtu", 2, "'@/f' is not a folder"},
      {"killed_while_writing_leaves_nothing", with({"ico.obj"}, [](const fs::path& d) { std::ofstream(d / "prev.vtu") << "previous"; }),
       "generate @/ico.obj -o @/prev.vtu --offset-surface @/off.vtp --method normal -q", -1, "",
       "SHELLMAP_TEST_SIGNAL_BEFORE_COMMIT=15 "},
      {"second_rename_fails_previous_outputs_stay",  // all or nothing: the first output is put back
       with({"ico.obj"}, [](const fs::path& d) { std::ofstream(d / "prev.vtu") << "previous"; std::ofstream(d / "prev.vtp") << "old"; }),
       "generate @/ico.obj -o @/prev.vtu --offset-surface @/prev.vtp --method normal -q", 2,
       "none of the 2 outputs was written", "SHELLMAP_TEST_FAIL_RENAME=2 "},
      {"second_rename_fails_new_outputs_vanish", copy({"ico.obj"}),
       "generate @/ico.obj -o @/new.vtu --offset-surface @/new.vtp --method normal -q", 2,
       "none of the 2 outputs was written", "SHELLMAP_TEST_FAIL_RENAME=2 "},
      {"grid_rename_fails_after_the_histogram", with({"shell.vtu"}, [](const fs::path& d) { std::ofstream(d / "h.csv") << "old"; }),
       "stretch @/shell.vtu -o @/x.vtu --histogram @/h.csv", 2, "none of the 2 outputs was written",
       "SHELLMAP_TEST_FAIL_RENAME=2 "},
      {"output_name_of_255_bytes", copy({}), "make-mesh icosphere -o @/" + std::string(251, 'n') + ".obj", 0, "642 vertices"},
      {"output_through_a_symlink_keeps_the_link",
       with({"ico.obj"}, [](const fs::path& d) { std::ofstream(d / "target.obj") << "old"; fs::create_symlink("target.obj", d / "link.obj"); }),
       "make-mesh icosphere -o @/link.obj && test -L @/link.obj && grep -c '^f ' @/target.obj", 0, "1280", "", "target.obj"},
      // Silently wrong: non-finite shells, counts that drop data, overlapping polygons.
      {"nan_point_stretch", text("nan.vtu", cat::one_tet_vtu(true, false)), "stretch @/nan.vtu --json", 2, "point 2 is not finite"},
      {"nan_point_check", text("nan.vtu", cat::one_tet_vtu(true, false)), "check @/nan.vtu", 2, "point 2 is not finite"},
      {"nan_texture_corner_check", text("nan.vtu", cat::one_tet_vtu(false, true)), "check @/nan.vtu", 2, "non-finite texture corner"},
      {"nan_texture_corner_optimize", text("nan.vtu", cat::one_tet_vtu(false, true)), "optimize @/nan.vtu -o @/o.vtu", 2, "non-finite texture corner"},
      {"tet_point_index_past_the_points_stretch", text("far.vtu", ascii_tet_vtu("0 1 2 100000000")), "stretch @/far.vtu", 2,
       "cell 0 has point index 100000000 out of range [0, 4)"},
      {"tet_point_index_negative_check", text("neg.vtu", ascii_tet_vtu("0 1 2 -5")), "check @/neg.vtu", 2,
       "cell 0 has point index -5 out of range"},
      // VTK 9.2's XML reader segfaults on a short ASCII cell-data array (found by fuzz_vtk_xml_files).
      {"ascii_cell_data_with_a_non_number_stretch", text("dot.vtu", ascii_tet_vtu("0 1 2 3", "0 . 0 1 0 0 0 1 0 0 0 1")),
       "stretch @/dot.vtu", 2, "cell data array 'TextureCorners': value 1 ('.') is not a number"},
      {"ascii_cell_data_too_short_check", text("short.vtu", ascii_tet_vtu("0 1 2 3", "0 0 0 1 0 0 0 1 0 0 0")),
       "check @/short.vtu", 2, "holds 11 values where 1 cells x 12 components need 12"},
      {"cell_offset_past_the_connectivity_check",  // VTK sizes the connectivity from it and aborts
       text("far.vtu", cat::replace_once(ascii_tet_vtu("0 1 2 3"), ">4</DataArray>", ">4000000000000</DataArray>")),
       "check @/far.vtu", 2, "offset 0 is 4000000000000, past the 4 connectivity values"},
      {"ascii_cell_data_too_short_map_texture",
       with({"shell.vtu"}, text("short.vtu", ascii_tet_vtu("0 1 2 3", "0 0 0 1"))),
       "map @/shell.vtu @/short.vtu -o @/m.vtp", 2, "holds 4 values where 1 cells x 12 components need 12"},
      {"vti_extent_past_the_file_volume", with({"shell.vtu"}, text("huge.vti", ascii_vti("0 100000 0 100000 0 100000", "0 1 0 1 0 1 0 1"))),
       "volume @/shell.vtu @/huge.vti -o @/v.vti --dims 8", 2, "WholeExtent \"0 100000 0 100000 0 100000\" spans"},
      {"vti_ascii_point_data_too_short_volume", with({"shell.vtu"}, text("short.vti", ascii_vti("0 1 0 1 0 1", "0 1 0 1 0 1 0"))),
       "volume @/shell.vtu @/short.vti -o @/v.vti --dims 8", 2, "holds 7 values where 8 points x 1 components need 8"},
      {"vti_ascii_texture_is_sampled", with({"shell.vtu"}, text("cube.vti", ascii_vti("0 1 0 1 0 1", "0 1 0 1 0 1 0 1"))),
       "volume @/shell.vtu @/cube.vti -o @/v.vti --dims 8 --json", 0, "\"voxels\": 512"},
      {"one_finite_tet_is_measured", text("one.vtu", cat::one_tet_vtu(false, false)), "stretch @/one.vtu --json", 0, "\"tets\": 1"},
      {"off_declares_fewer_faces", text("short.off", cat::replace_once(ico_off, "642 1280 0", "642 1270 0")),
       "info @/short.off", 2, "data after the 1270 faces"},
      {"ply_declares_fewer_faces", text("short.ply", cat::replace_once(ico_ply, "element face 1280", "element face 1270")),
       "info @/short.ply", 2, "after the last element"},
      {"crossing_polygon", text("bow.obj", "v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 2 0\nv 1 3 0\nf 1 2 3 4 5\n"), "info @/bow.obj", 2,
       "line 6: face 0: the polygon crosses itself"},
      {"concave_quad_is_two_triangles_inside_it",
       text("quad.obj", "v 0 0 0\nv 2 0 0\nv 0.5 0.5 0\nv 0 2 0\nf 1 2 3 4\n"), "info @/quad.obj --json", 0,
       "\"degenerate_faces\": 0"},
      // Messages: overflow, byte-order mark, empty STL, formats the readers refuse.
      {"height_infinite", copy({"ico.obj"}), "generate @/ico.obj -o @/s.vtu --height inf", 2, "finite"},
      {"height_overflows", copy({"ico.obj"}), "generate @/ico.obj -o @/s.vtu --height 1e300", 2, "overflows"},
      {"coordinate_overflows", text("big.obj", "v 0 0 0\nv 1e308 0 0\nv 0 1 0\nf 1 2 3\n"), "info @/big.obj", 2,
       "vertex 1: coordinate 1e+308 overflows"},
      {"byte_order_mark_keeps_the_first_vertex", text("bom.obj", "\xEF\xBB\xBF" + tri + "f 1 2 3\n"), "info @/bom.obj --json",
       0, "\"vertices\": 3"},
      {"empty_ascii_stl", text("e.stl", "solid empty\nendsolid empty\n"), "info @/e.stl", 2, "without any facet"},
      {"shell_as_legacy_vtk_is_refused_up_front", copy({"ico.obj"}), "generate @/ico.obj -o @/s.vtk --method normal -q", 2,
       "use .vtu"},
      {"truncated_vtu", text("cut.vtu", shell.substr(0, shell.size() / 2)), "stretch @/cut.vtu", 2, "cut.vtu"},
      {"non_utf8_name_in_json", text("\xff.obj", tri + "f 1 2 3\n"), "info --json @/\xff.obj", 0, "\"faces\": 1"},
      {"path_too_long", copy({"shell.vtu"}), "stretch @/shell.vtu -o @/" + std::string(300, 'p') + ".vtu", 2,
       "longer than 255 bytes"},
      {"optimize_intrinsic_names_the_texture_space", copy({"intrinsic.vtu"}), "optimize @/intrinsic.vtu -o @/o.vtu", 2,
       "texture space is 'intrinsic'"},
      {"mobius_strip_genus", text("mobius.obj", cat::mobius_obj()), "info @/mobius.obj", 0, "undefined (not orientable)"},
      // Input numbering: ids in messages and in BaseVertexId are the file's, though unused vertices are dropped.
      {"unused_vertices_then_a_non_manifold_vertex",  // v 4 (id 3) is the tip of two fans
       text("bow.obj", "v 9 9 9\nv 8 8 8\nv 7 7 7\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 4 5 6\nf 4 7 8\n"),
       "generate @/bow.obj -o @/s.vtu --method normal -q", 2, "vertex 3 joins more than one fan"},
      {"a_quad_then_a_face_of_zero_area",  // triangle 2 of the cleaned mesh is face 1 of the file
       text("flat.obj", "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nf 2 3 4 5\nf 3 6 7\n"),
       "generate @/flat.obj -o @/s.vtu --method normal -q", 2, "face 1 has zero area"},
      {"unused_vertices_keep_input_ids_in_base_vertex_id", text("oct.obj", octahedron_with_unused_vertices()),
       "generate @/oct.obj -o @/s.vtu --method normal -q", 0, "", "", "", base_vertex_ids_are_input_ids},
  };
  return cases;
}

TEST(bad_input_catalogue, EveryCaseIsRefusedCleanlyOrAcceptedRightly) {
  const fs::path root = shellmaps::test::scratch_dir("bad_input_catalogue");
  const fs::path base = root / "base";
  fs::create_directories(base);
  // The good inputs the bad ones are made from (built with this binary: SHELLMAP_EXE).
  const std::string ok = std::string(SHELLMAP_EXE);
  for (const char* f : {"ico.obj", "ico.ply", "ico.off", "ico.vtp"})
    ASSERT_EQ(run_command(ok + " make-mesh icosphere -o " + quoted((base / f).string()), base).exit_code, 0) << f;
  ASSERT_EQ(run_command(ok + " generate " + quoted((base / "ico.obj").string()) + " -o " +
                            quoted((base / "shell.vtu").string()) + " --method normal -q",
                        base)
                .exit_code,
            0);
  ASSERT_EQ(run_command(ok + " generate " + quoted((base / "ico.obj").string()) + " -o " +
                            quoted((base / "intrinsic.vtu").string()) + " --method normal --texture intrinsic -q",
                        base)
                .exit_code,
            0);
  std::map<Outcome, int> counts;
  for (const Case& c : catalogue(base)) {
    SCOPED_TRACE(c.name);
    const fs::path dir = root / c.name;
    fs::create_directories(dir);
    c.setup(dir);
    std::string why;
    const Outcome o = judge(c, dir, why);
    ++counts[o];
    EXPECT_TRUE(o == kRefusedCleanly || o == kAccepted) << c.name << ": " << kOutcomeNames[o] << " (" << why << ")";
  }
  std::cout << "bad-input catalogue (" << exe() << "):\n";
  for (int o = kRefusedCleanly; o <= kUnclear; ++o)
    std::cout << "  " << kOutcomeNames[o] << ": " << counts[static_cast<Outcome>(o)] << "\n";
  fs::remove_all(root);
}

}  // namespace
