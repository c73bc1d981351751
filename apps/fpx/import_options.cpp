#include "import_options.hpp"

#include <cmath>

#include "fpx/geometry/input_error.hpp"

namespace fpx::cli {

using geometry::InputError;

void add_import_options(CLI::App& c, ImportOptions& o, const std::string& plan_name) {
  c.add_option(plan_name, o.input,
               "Floor plan or environment: maze|warehouse, an environment YAML, a ROS map YAML, "
               "image (PNG/PGM/BMP), HouseExpo JSON, DXF, GeoJSON or fpx plan JSON")
      ->required();
  c.add_option("--format", o.format,
               "Input format: auto|ros|image|houseexpo|dxf|geojson|plan (default: by extension)");
  auto* raster = "Raster input";
  c.add_option("--resolution", o.resolution, "Bare images: metres per pixel (required for images)")
      ->group(raster);
  c.add_option("--origin", o.origin,
               "Bare images: pose of the lower-left pixel corner x,y[,yaw] [m, m, rad]")
      ->delimiter(',')
      ->expected(2, 3)
      ->group(raster);
  c.add_flag("--negate", o.negate, "Bare images: dark pixels are free (map_server negate: 1)")
      ->group(raster);
  c.add_option("--occupied-thresh", o.occupied_thresh,
               "Bare images: p above this is occupied (default 0.65)")
      ->group(raster);
  c.add_option("--free-thresh", o.free_thresh, "Bare images: p below this is free (default 0.196)")
      ->group(raster);
  c.add_option("--mode", o.mode, "Bare images: trinary|scale|raw (default trinary)")->group(raster);
  c.add_option("--unknown", o.unknown, "Unknown cells are: occupied (default) or free")
      ->group(raster);
  c.add_option("--occupied-min", o.occupied_min,
               "Cells with value >= this (0..100) are obstacles (default 50)")
      ->group(raster);
  c.add_option("--simplify", o.simplify,
               "Boundary simplification tolerance [m] (default 0.05; 0 = exact cell edges)")
      ->group(raster);
  c.add_option("--min-passage-width", o.min_passage_width,
               "Close free passages narrower than this before tracing (opening with a disc) [m] "
               "(default 0 = off; e.g. 0.2 removes SLAM slits inside clutter)")
      ->group(raster);
  c.add_option("--max-pixels", o.max_pixels,
               "Refuse images with more pixels than this (default 200000000)")
      ->group(raster);
  auto* vector = "Vector input";
  c.add_option("--layer", o.layers, "DXF: keep only these layers (repeatable; default all)")
      ->group(vector);
  c.add_option("--dxf-layers", o.dxf_layers,
               "DXF without --layer: auto (AIA/NCS wall layers, else layers named like walls, "
               "else all; the choice is in the notes) or all (every layer; hatches are outlines "
               "only) (default auto)")
      ->group(vector);
  c.add_option("--units", o.units, "DXF: drawing units m|cm|mm|in|ft, overriding $INSUNITS")
      ->group(vector);
  c.add_option("--role", o.roles,
               "GeoJSON: KEY=VALUE:free|wall|obstacle|opening|start|ignore, a role for the "
               "features whose property KEY is VALUE (* = any), before fpx:role and the WRLD, "
               "IMDF and OSM indoor tables (repeatable; `fpx info` lists the roles found)")
      ->group(vector);
  c.add_option("--level", o.level,
               "GeoJSON: the level to import from a multi-level file (IMDF level name, short "
               "name, ordinal or id; OSM level value); a file with several lists them")
      ->group(vector);
  c.add_option("--dangling-wall-thickness", o.dangling_wall_thickness,
               "Thickness given to walls with free space on both sides [m] (default 0.05)")
      ->group(vector);
  c.add_option("--min-region-width", o.min_region_width,
               "Drop other free regions narrower than this [m] (default 0.3; 0 keeps all)");
  c.add_option("--start", o.start,
               "The plan is the free region containing x,y [m] (default: largest region)")
      ->delimiter(',')
      ->expected(2);
}

}  // namespace fpx::cli
