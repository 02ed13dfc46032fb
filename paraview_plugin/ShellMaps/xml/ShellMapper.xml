<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsShellMapper" class="vtkShellMapper" label="Shell Mapper">
      <Documentation short_help="Map a geometric texture into a shell, or shell points back to texture space."
                     long_help="The shell map at work: a tile in texture space is laid out over the UV domain and mapped into the shell through its tets.">
        Forward: the Geometry input is a tile in its own units, fitted into [0,1]^2 x [0,1]
        (Fit). It is laid out over the texture domain of the Shell input (copies of side TileSize in UV, or
        once over the whole domain when TileSize is 0), w scaled to the texture height, the
        edges of its triangles split down to EdgeTolerance (0: the median shortest texture-tet edge),
        and every point mapped into the shell by the barycentric coordinates of its texture
        tet; a triangle crossing a chart seam is carried whole into the neighbouring chart by
        the seam's transition (CrossSeams). Inverse: the Geometry input lies in shell space and is mapped to texture space.
        Point data is interpolated, cell data copied. Point arrays Outside (1 where the point
        lies in no tet; it keeps its position), TetId, TileCopy; field data MappedPoints,
        OutsidePoints, TileCopies.
      </Documentation>
      <InputProperty name="Shell" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The shell grid (output of Shell Generator) with the cell array TextureCorners.</Documentation>
      </InputProperty>
      <InputProperty name="Geometry" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The tile (forward, in [0,1]^3 tile units) or shell-space geometry (Inverse).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TileSize" label="Tile Size" command="SetTileSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>UV side of one tile copy; 0 places the tile once over the whole UV domain.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SubdivideEdges" label="Subdivide Edges" command="SetSubdivideEdges" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Split triangle edges longer than EdgeTolerance so that mapped triangles follow the tets.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EdgeTolerance" label="Edge Tolerance" command="SetEdgeTolerance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Longest texture-space edge after subdivision; 0 uses the median shortest texture-tet edge (the local tet size).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Fit" command="SetFit" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Box (each axis onto [0,1])"/>
          <Entry value="2" text="Uniform (proportions kept)"/>
          <Entry value="0" text="None (the tile is in [0,1]^3 already)"/>
        </EnumerationDomain>
        <Documentation>How the tile's bounding box is fitted into the unit tile before it is laid out: each axis onto [0,1], or all axes by one factor (largest extent 1, centred), or not at all. A flat axis keeps a value in [0,1].</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CrossSeams" label="Cross Seams" command="SetCrossSeams" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Carry triangles whole across chart seams: a triangle with corners in different charts, or partly or wholly between charts next to a seam, is mapped through the neighbouring chart by the seam's 2D similarity, so the geometry continues across the seam (cell array SpansCharts flags what stays torn).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Inverse" command="SetInverse" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Map shell-space points to texture space instead.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads for point location; 0 uses SHELLMAPS_NUM_THREADS or every core. The results do not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/ShellMapper.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
