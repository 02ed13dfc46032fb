<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ShellMapsOBJMeshReader" class="vtkOBJMeshReader" label="ShellMaps OBJ Mesh Reader">
      <Documentation short_help="Read a .obj triangle mesh for shell generation.">
        Reads a Wavefront OBJ triangle mesh keeping one point per 'v' line: texture coordinates ('vt') stay per face corner in the 6-component cell array CornerUV, so UV seams do not split the surface (VTK's own OBJ reader splits points at seams, which breaks a shell's connectivity). Polygons are fan-triangulated.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .obj file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="obj" file_description="ShellMaps OBJ mesh" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
