<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsShellMeshRepair" class="vtkShellMeshRepair" label="Shell Mesh Repair">
      <Documentation short_help="Repairs a dirty triangle mesh so that Shell Generator accepts it."
                     long_help="Merges coincident vertices, removes collapsed, duplicate and zero-area faces, splits non-manifold edges and vertices, reorients faces and drops unreferenced vertices.">
        The same repair as `shellmap repair`: vertices closer than MergeTolerance times the
        bounding-box diagonal are merged; faces with a repeated vertex and faces repeating an
        earlier one are removed; non-manifold edges and vertices are split (CGAL
        orient_polygon_soup); faces are turned to agree with the majority of their component and
        closed components outward; zero-area faces are removed by edge collapse or flip (CGAL
        remove_degenerate_faces). With Self Intersections on, faces that cross others are repaired
        too: closed parts that pass through each other are replaced by their union, the rest is
        remeshed (CGAL remove_self_intersections) or, where that fails, cut out and the holes
        filled. Field data counts each repair. A mesh that cannot be repaired
        (not orientable, non-finite points) is refused with the edge or vertex named.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh (polygons are triangulated).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MergeTolerance" label="Merge Tolerance" command="SetMergeTolerance" number_of_elements="1" default_values="1e-09">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Vertices closer than this fraction of the bounding-box diagonal are merged; 0 merges none.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SelfIntersections" label="Self Intersections" command="SetSelfIntersections" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also repair faces that cross other faces (as shellmap repair --self-intersections): a base that crosses itself admits no valid shell.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/ShellMeshRepair.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
