<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellMapsShellGenerator" class="vtkShellGenerator" label="Shell Generator">
      <Documentation short_help="Build the shell (offset surface and tets) of a triangle mesh."
                     long_help="Builds the offset surface of a triangle mesh at a height and the shell of consistently split tetrahedra between them, with texture coordinates.">
        Builds the offset surface S' of a triangle mesh at height h with the same
        connectivity, in one or more layers: by default with the barrier method (a descent
        from a thin valid extrusion that never lets a tet invert, certified free of
        self-intersections), or by the Poisson method of Ye et al. 2007, its literal
        least-squares reading, the normal offset (Cohen et al. 1996) or the
        distance-gradient offset (Peng et al. 2004). Output 0
        (Shell) is the tetrahedral shell: every prism between the layers split into three
        tets consistently, with the cell array TextureCorners (the (u, v, w) of each tet
        corner) that Tet Stretch measures against. Output 1 is the offset surface.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>A closed or open, manifold, consistently oriented triangle mesh (polygons are triangulated). It needs no point array; a one-component point array can serve as Height Array.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Poisson (Ye et al. 2007)"/>
          <Entry value="1" text="Poisson, literal least squares"/>
          <Entry value="2" text="Normal offset (Cohen et al. 1996)"/>
          <Entry value="3" text="Distance gradient (Peng et al. 2004)"/>
          <Entry value="4" text="Barrier (inversion-free, full thickness)"/>
        </EnumerationDomain>
        <Documentation>How the offset surface is built. Poisson offsets every triangle on its own and stitches the detached prisms by one sparse solve; the literal least-squares reading solves the paper's rectangular system; normal moves each vertex along its angle-weighted normal; distance gradient flows each vertex along the gradient of the distance to the surface; barrier starts from a thin valid extrusion and descends an energy that never lets a tet invert, certified free of self-intersections.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The shell's height h: a fraction of the bounding-box diagonal when Height Is Fraction is on (the paper uses 0.1), else in the units of the input points. Must be positive.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HeightIsFraction" label="Height Is Fraction" command="SetHeightIsFraction" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Read Height (and the height array) as a fraction of the bounding-box diagonal instead of an absolute length.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="HeightArrayName" command="SetHeightArrayName" number_of_elements="1" default_values="" label="Height Array">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>A point array of the input giving a height per vertex (variable thickness), read like Height. None uses the global Height.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PreventIntersections" label="Prevent Intersections" command="SetPreventIntersections" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Detect self-intersections and inverted tets exactly and lower the height only where they occur, stepping back toward the requested height as far as validity allows. The height reached is in the AchievedHeight arrays. The barrier method certifies its shell with the same exact detection whatever this setting.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BarrierIterations" label="Barrier Iterations" command="SetBarrierIterations" number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Barrier method only: the number of descent iterations in all.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="4"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="BarrierTolerance" label="Barrier Tolerance" command="SetBarrierTolerance" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Barrier method only: the descent stops when one step lowers the energy by less than this fraction of it.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="4"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="Solver" command="SetSolver" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Direct on rank 0 (gather the pieces)"/>
          <Entry value="1" text="Distributed (PETSc CG + multigrid over the ranks)"/>
        </EnumerationDomain>
        <Documentation>Where the Poisson system is solved in MPI runs (shown with the advanced properties). Direct: the pieces are gathered on rank 0 and solved there by a sparse Cholesky factorization; the other ranks output nothing. Distributed: each rank keeps its piece (apply Generate Global Ids before Redistribute DataSet; triangles only), the ranks solve one system by conjugate gradients with algebraic multigrid (PETSc), and each rank outputs the tets of its own faces, numbered by point and cell GlobalIds as in a serial run. With Prevent Intersections on, the prevention loop runs across the ranks: offending triangles are found also between pieces, their vertices agree on every rank that holds them, and the heights are lowered by the serial rule, so the rounds, the lowered vertices and the shell equal the direct run (field data PreventionIterations, PreventionStop, LoweredVertices, MinAchievedHeightFraction; AchievedHeight arrays); a mesh with a vertex that has no valid extrusion direction (the direct path pins it on a refined mesh) is refused. The base mesh is checked and oriented as on the direct path, on the whole mesh (edges matched across the pieces by global ids): the same refusals and messages, faces flipped as the direct path flips them (field data ReorientedFaces). Distributed serves the Poisson method with the intrinsic texture space; the other methods stay gathered on rank 0 (field data Solver says so) and are refused above Max Gathered Faces.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaxGatheredFaces" label="Max Gathered Faces" command="SetMaxGatheredFaces" number_of_elements="1" default_values="4000000" panel_visibility="advanced">
        <Documentation>With Solver Distributed, methods that stay gathered on rank 0 refuse meshes of more base faces times layers than this.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="MaxHeightRatio" label="Max Height Ratio" command="SetMaxHeightRatio" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1" max="3"/>
        <Documentation>The height ceiling R: no shell vertex lies farther than R times its height from its base vertex (layer l of k: l R h / k). 1 keeps the shell within the height asked for; above 1 the offset may fluctuate above it. The barrier method holds the ceiling during its descent and Poisson is clamped to it; the distance-gradient baseline is left as published and may exceed it. The field data MaxOffsetOverH and MeanOffsetOverH report the offsets reached.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Layers" command="SetLayers" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>Number k of stacked layers; the shell has 3 k F tets for F triangles.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TextureSpace" label="Texture Space" command="SetTextureSpace" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Automatic (UV when the mesh has UVs, else Atlas)"/>
          <Entry value="0" text="Intrinsic (detached right prisms)"/>
          <Entry value="1" text="UV (the mesh's texture coordinates)"/>
          <Entry value="2" text="LSCM (a conformal chart of a disk-shaped mesh)"/>
          <Entry value="3" text="Atlas (a multi-chart texture atlas of any mesh)"/>
        </EnumerationDomain>
        <Documentation>The texture space the shell map is measured against (Automatic: the mesh's UVs when it has them, else an atlas, so that tiles can be mapped): the mesh's own per-corner UVs with w from 0 to H, or each prism's detached right prism (needs no UVs and measures the offset alone), or LSCM: a least-squares conformal map computed for a mesh without UVs that is a topological disk (one boundary loop, genus 0), or Atlas: a multi-chart texture atlas (as the Texture Atlas filter makes) for any manifold mesh without UVs.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Shell" index="0"/>
      <OutputPort name="Offset Surface" index="1"/>
      <Hints>
        <ShowInMenu category="Shell Maps" icon=":/ShellMaps/ShellGenerator.png"/>
        <!-- The offset surface is the shell's outer boundary: shown too, it would z-fight with the
             shell and with Tet Stretch's colours on it. Its eye in the Pipeline Browser shows it. -->
        <View type="None" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
