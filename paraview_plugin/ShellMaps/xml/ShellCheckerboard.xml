<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsShellCheckerboard" class="vtkShellCheckerboard" label="Shell Checkerboard">
      <Documentation short_help="Volumetric checkerboard of texture coordinates on any dataset lying in a shell."
                     long_help="Colours the points of a dataset in shell space by the checkerboard of their texture coordinates (the paper's Figures 8-9).">
        Each point of the Input (the offset surface, a slice through the shell, the shell
        itself) is mapped to texture space through the tets of the Shell input and coloured by
        the parity of its cube of side CellSize (0: half the texture height), anchored at the
        texture domain's corner shifted down by half a cube in w. Point arrays Checkerboard
        (0 or 1, -1 outside the shell) and TexturePoint; field data CheckerboardCellSize and
        OutsidePoints.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>Any dataset lying in the shell.</Documentation>
      </InputProperty>
      <InputProperty name="Shell" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The shell grid (output of Shell Generator) with the cell array TextureCorners.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="CellSize" label="Cell Size" command="SetCellSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Side of one checkerboard cube in texture units; 0 = half the texture height.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads for point location; 0 uses SHELLMAPS_NUM_THREADS or every core.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/ShellCheckerboard.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
