<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeFit" class="vtkPolycubeFit" label="Polycube Fit">
      <Documentation short_help="B-spline solids on a pillowed polycube, of a given polycube labelling of the boundary or of one found from the shape."
        long_help="The whole fitting chain on a pillowed polycube: the polycube of a labelling of the boundary with the six directions, the map of the tet mesh onto it, its blocks, and the curves, faces, solids and smoothing stages on every block.">
        The charts of the labelling (connected regions of one direction, cell data PatchId 0..5:
        -X +X -Y +Y -Z +Z on the Labels surface; without Labels, found from the shape: the solid
        deformed towards a polycube, its boundary labelled by the deformed normals, made compact
        and repaired) become the faces of a polycube in the shape's
        proportions; every cell is a core block, every boundary square a frustum of a pillow
        layer along the whole boundary, so protrusions and long parts get blocks of their own.
        The tet mesh is mapped onto the polycube (boundary onto the charts' planes, harmonic
        interior, untangled), each block sampled through the map, and the chain of the pillow
        method fitted on every block, curve and face: certified det J &gt; 0. The pillow
        (PillowStart and the stage filters) is the one-cube case. Output: Solids (one control
        net per block; field data Layout, FittingErrorRMS, BoundaryDistance...) and Partition
        (the sampled blocks).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>A tet mesh of one genus-0 solid (TetGenMesh's output).</Documentation>
      </InputProperty>
      <InputProperty name="Labels" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1"/>
        <Documentation>Optional: the mesh's boundary triangles (matched by point coordinates) with cell data PatchId, each triangle's direction, 0..5 for -X, +X, -Y, +Y, -Z, +Z. Without it the labelling is found from the shape.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Grid" command="SetGrid" number_of_elements="4" default_values="0 0 0 0">
        <Documentation>Control points per direction class: the first value for the cells' classes, the fourth across the pillow layer (the second and third unused). Zeros: from the mesh's density per block.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Degree" command="SetDegree" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="5"/>
        <Documentation>Polynomial degree in each direction.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="300" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>GFD iterations per problem (Algorithm 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Until" command="SetUntil" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="curves (eq. 16)"/>
          <Entry value="1" text="surfaces (eq. 20)"/>
          <Entry value="2" text="solids (eq. 24)"/>
          <Entry value="3" text="smoothing (eq. 25) and quality pass"/>
        </EnumerationDomain>
        <Documentation>The last stage run: one PolycubeFit per stage shows the chain stage by stage.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Trivariate Splines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
