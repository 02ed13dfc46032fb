<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsTextureAtlas" class="vtkTextureAtlas" label="Texture Atlas">
      <Documentation short_help="A texture atlas (per-corner UVs) for any triangle mesh."
                     long_help="Cuts the surface into disk charts, flattens each by LSCM, splits charts whose 2D stretch is too high, and packs them into the unit square.">
        Charts by region growing on face normals, cut until every chart is a topological
        disk; each chart flattened by least-squares conformal maps and split while its
        normalized 2D L2 stretch (Sander et al. 2001) exceeds Max Stretch, up to Max Charts;
        charts scaled to one texel density and packed into [0,1]^2 with a gutter. Output: the
        input points and triangles with the cell arrays CornerUV (u0 v0 u1 v1 u2 v2 per
        triangle, seams kept), ChartId and L2Stretch2D, and field data Charts,
        GlobalL2Stretch2D, GlobalLinfStretch2D and PackingEfficiency. Feed it to Shell
        Generator with the UV texture space.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A manifold, consistently oriented triangle mesh (closed or open, any genus).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaxStretch" label="Max Stretch" command="SetMaxStretch" number_of_elements="1" default_values="1.15">
        <DoubleRangeDomain name="range" min="1.0" max="3.0"/>
        <Documentation>Split charts whose normalized 2D L2 stretch exceeds this (1 = isometric).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxCharts" label="Max Charts" command="SetMaxCharts" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Stop splitting for stretch at this many charts; 0 means no limit.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxNormalDeviation" label="Max Normal Deviation" command="SetMaxNormalDeviation" number_of_elements="1" default_values="50" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="180"/>
        <Documentation>Degrees: the initial charts grow while a face's normal stays this close to the chart's mean normal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gutter" command="SetGutter" number_of_elements="1" default_values="0.001953125" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.099"/>
        <Documentation>Gap between charts and at the border, as a fraction of the unit square's side.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RotateCharts" label="Rotate Charts" command="SetRotateCharts" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Rotate each chart to its minimal-area bounding box before packing.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/TextureAtlas.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
