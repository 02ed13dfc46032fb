<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsTetStretch" class="vtkTetStretch" label="Tet Stretch">
      <Documentation short_help="Per-tet and global stretch of a shell map."
                     long_help="Measures the distortion of a shell map: for every tet, the affine map from its texture corners to its shell corners.">
        For every tetrahedron of a shell (the output of Shell Generator) the affine map
        J from its texture corners (cell array TextureCorners) to its shell corners, its
        singular values G1 &gt;= G2 &gt;= G3, and the cell arrays L2Stretch
        (sqrt((G1^2+G2^2+G3^2)/3)), LinfStretch (G1), MinSingularValue (G3),
        JacobianDeterminant, ShellVolume, TextureVolume and NormalizedL2Stretch (L2Stretch
        times the global normalization: scale-free, 1 for a similarity; the array shown by
        default, on the fixed range 1 to 1.5). Field data: GlobalL2Stretch
        (normalized, the figure the paper prints; 1 is the lower bound), GlobalL2StretchRaw,
        GlobalLinfStretch, GlobalLinfStretchRaw, InvertedTetCount, TetCount. In parallel
        runs the global figures are reduced across ranks and equal the serial ones.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A shell grid of tetrahedra with the cell array TextureCorners.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads for the per-tet loop; 0 uses SHELLMAPS_NUM_THREADS or every core. The results do not depend on it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReduceAcrossProcesses" label="Reduce Across Processes" command="SetReduceAcrossProcesses" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Reduce the global sums across MPI ranks so every rank reports the figures of the whole shell.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/TetStretch.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
