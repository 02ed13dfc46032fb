<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsShellVolumeTexture" class="vtkShellVolumeTexture" label="Shell Volume Texture">
      <Documentation short_help="Sample a volume texture in world space through the inverse shell map."
                     long_help="A volume texture (an image over the unit tile, or a procedural checker, noise or rings) sampled on a world-space grid over the shell through the inverse shell map.">
        Each point of a regular grid over the shell's bounds is located in a shell tet; the
        barycentric combination of that tet's texture corners gives (u, v, w), and the texture
        is read there (trilinear), repeated over texture space like a geometric tile (copies of
        side TileSize in UV, w over the texture height). Points in no tet are blanked
        (vtkGhostType), so the image volume-renders as it is. Output 0: the image with the point
        array VolumeTexture; output 1: the shell with VolumeTexture at its points.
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
      <InputProperty name="Texture" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: an image over the unit tile (its extent stretched onto [0,1]^3; its point scalars). Without it, the procedural texture is used.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ProceduralTexture" label="Procedural Texture" command="SetProceduralTexture" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Checker"/>
          <Entry value="1" text="Noise"/>
          <Entry value="2" text="Rings"/>
        </EnumerationDomain>
        <Documentation>The built-in texture when no Texture image is given: a 4 x 4 x 2 checker, periodic value noise, or rings around the tile's axis.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TileSize" label="Tile Size" command="SetTileSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>UV side of one texture copy; 0 places it once over the whole UV domain.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplingDimensions" label="Sampling Dimensions" command="SetSamplingDimensions" number_of_elements="3" default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2" max="1024 1024 1024"/>
        <Documentation>Grid points along x, y and z; the grid spans the shell's bounds.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Volume" index="0"/>
      <OutputPort name="Shell" index="1"/>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/ShellVolumeTexture.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
