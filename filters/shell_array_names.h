#pragma once
// The output contract of vtkShellGenerator (read by vtkTetStretch, vtkShellValidity,
// vtkShellTextureOptimizer, vtkShellMapper, the CLI and the scripts):
//   points layer-major: shell vertex (l, i) is point l*n + i;
//   cells VTK_TETRA, tet 3*(l*F + f) + j is tet j (spec §2) of prism (f, l);
//   cell arrays  TextureCorners (12 doubles: (u,v,w) of the 4 corners in point order),
//                TextureOrientation (+1, or -1 on a mirrored UV chart), PrismId, Layer;
//   point arrays BaseVertexId (the base vertex, numbered as in the input file: the
//                input's InputVertexId when the reader dropped vertices), Layer;
//   field data   Method, Height, Layers, TextureSpace, BaseVertices, BaseFaces.
namespace shellmaps::arrays {
inline constexpr const char* TextureCorners = "TextureCorners";
inline constexpr const char* TextureOrientation = "TextureOrientation";
inline constexpr const char* PrismId = "PrismId";
inline constexpr const char* Layer = "Layer";
inline constexpr const char* BaseVertexId = "BaseVertexId";
inline constexpr const char* Method = "Method";
inline constexpr const char* Height = "Height";
inline constexpr const char* Layers = "Layers";
inline constexpr const char* TextureSpace = "TextureSpace";
inline constexpr const char* BaseVertices = "BaseVertices";
inline constexpr const char* BaseFaces = "BaseFaces";
}  // namespace shellmaps::arrays
