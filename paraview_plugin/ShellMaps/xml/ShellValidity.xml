<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsShellValidity" class="vtkShellValidity" label="Shell Validity">
      <Documentation short_help="Exact self-intersection and inversion check of a shell."
                     long_help="Marks the tets and offset faces that make a shell invalid, with exact predicates.">
        Checks a shell (the output of Shell Generator) exactly (CGAL's exact predicates, an
        AABB hierarchy): offset faces that intersect other offset faces or the base
        surface, tets of non-positive volume and degenerate offset faces. Cell arrays
        (0/1 per tet): InvertedTet, SelfIntersectingFace, BaseIntersectingFace,
        DegenerateFace and Offending (any of them). Field data: OffsetSelfIntersections,
        OffsetBaseIntersections (pairs), InvertedTets, DegenerateFaces, Valid (1/0) and
        DetectionSeconds. Threshold on Offending to see where a shell fails.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A shell grid of tetrahedra as Shell Generator writes it (points layer by layer, cell arrays PrismId and Layer).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads for the pair and tet tests; 0 uses 2. The results do not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/ShellValidity.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
