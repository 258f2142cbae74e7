<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SingleSolidFit" class="vtkSingleSolidFit" label="Single Solid Fit">
      <Documentation short_help="One unconstrained B-spline solid over the whole cube parameterization (the paper's comparison method).">The comparison method of the paper (its ref. [20]): one trivariate B-spline solid over the whole cube parameterization, fitted to every tet vertex by least squares, with no pillow partition and no validity constraint. Use ScaledJacobian on its output to see where it folds.</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3"/>
        <Documentation>A tet mesh with point data CubeCoords: the second output of PillowPartition.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Grid" command="SetGrid" number_of_elements="4" default_values="0 0 0 0">
        <Documentation>The pillow grid M, N, K, L to compare with: the single solid gets M+2(L−1) × N+2(L−1) × K+2(L−1) control points. All zeros: chosen from the mesh size as for the pillow method.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Degree" command="SetDegree" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="5"/>
        <Documentation>Polynomial degree in each direction (uniform clamped knot vectors).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Trivariate Splines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
