<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsShellTextureOptimizer" class="vtkShellTextureOptimizer" label="Shell Texture Optimizer">
      <Documentation short_help="Lowers the stretch of a shell map by moving its upper-layer texture coordinates."
                     long_help="Texture-space optimization of a shell map (Ye et al. 2007, section 3.2, after Sander et al. 2001).">
        Moves the texture vertices of the top layer (or of every layer above the base) of a
        shell in a layered texture space ('uv' or 'lscm') within their planes w = const, one
        vertex at a time, to lower the global normalized L2 stretch. Vertices on a UV chart
        boundary stay fixed, seams stay consistent inside each chart, and a move is accepted
        only when it lowers the global L2 stretch and inverts no texture tetrahedron. The
        output is the input with the cell array TextureCorners replaced, and field data
        L2Before, L2After, LinfBefore, LinfAfter, InvertedBefore, InvertedAfter,
        OptimizerIterations, MovedVertices, MovableVertices, AcceptedMoves and OptimizerTime.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A shell from Shell Generator with a 'uv' or 'lscm' texture space (cell array TextureCorners).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Passes over the movable texture vertices; each pass visits them in decreasing order of their local L2 stretch.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Seed of the random search directions; the same seed gives the same result.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AllLayers" label="All Layers" command="SetAllLayers" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>For shells of several layers, also move the texture vertices of the layers between the base and the top.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Directions" command="SetDirections" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Random directions tried per vertex and pass, each with a bisection line search within a radius tied to the local edge length.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/ShellTextureOptimizer.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
