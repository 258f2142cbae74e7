<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CurveFit" class="vtkCurveFit" label="Curve Fit">
      <Documentation short_help="Builds the initial solids of the 7 pillow blocks by sampling the parameterization (paper §5.">Builds the initial solids of the 7 pillow blocks by sampling the parameterization (paper §5.2) and fits the 32 block edges with B-spline curves by the GFD algorithm (eq. 16: fitting + cone-aperture validity term, Proposition 1 and compatibility constraints, end points fixed). Output blocks: Solids (the 7 control nets) and Partition, whose point data BoundaryDistance is each outer vertex's distance to these solids and FitError each vertex's distance |H(u_i) − V_i| from its point of the solids (colour by them to see where they miss the input).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkMultiBlockDataSet"/></DataTypeDomain>
        <Documentation>The PillowPartition output: 7 sub-volume tet meshes with point data BlockCoords and CubeCoords.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Grid" command="SetGrid" number_of_elements="4" default_values="0 0 0 0">
        <Documentation>Control points M, N, K of the core solid and L across each pillow layer (the paper's m × n × k × l). All zeros: chosen from the mesh size so the fitting error stays below 1% of the bounding-box diagonal.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Degree" command="SetDegree" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="5"/>
        <Documentation>Polynomial degree of the B-spline solids in each direction (clamped knot vectors).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="KnotUniformShare" command="SetKnotUniformShare" number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>Beyond the paper: where the knots of the cube's three axes lie. 1: uniform knots, as in the paper. Below 1: each axis's knot spans hold equal shares of a density mixing the uniform one (this share) with the outer surface's area per unit of that axis, so features that the face maps crowd into a small part of a face (fingers, fins) get narrower spans. The knots across the pillow layer stay uniform; shared curves and faces keep one grid.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LambdaC" command="SetLambdaC" number_of_elements="1" default_values="0.0001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>λc of eq. (16): weight of the validity energy E_val (cone aperture of the control polygon's difference vectors) against the fitting energy E_fit (weight 1 − λc). Energies are normalized, so one value serves every model.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ParameterCorrection" command="SetParameterCorrection" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Rounds of parameter correction (beyond the paper; Hoschek 1988): after the fit, the parameters of the curve's data points move to their foot points on the fitted curve, and the curve is fitted again from there; only where the foot point lies within CorrectionReach of the data's extent (farther, the fit misses a feature and its foot point means nothing). The fit then follows the shape instead of where the partition's map put each vertex along it, which matters where that map crowds a feature. 0: the partition's parameters, as in the paper.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CorrectionReach" command="SetCorrectionReach" number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="1"/>
        <Documentation>Beyond the paper, with ParameterCorrection: the farthest foot point that moves its data point's parameters, as a share of the bounding-box diagonal of the curve's data. Farther, the fit misses a feature (a fin, a finger), and the foot point is no better a parameter than the map's. 1: every foot point.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Validity" command="SetValidity" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (Propositions 1-3)"/>
          <Entry value="1" text="Certified (Bernstein coefficients of det J)"/>
        </EnumerationDomain>
        <Documentation>Validity constraint kept by every GFD move: the paper's sufficient conditions (Propositions 1-3 on every sub-grid) or the exact certificate (det J &gt; 0 proven from the Bernstein coefficients of det J on every Bézier element the move touches).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="300" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Upper bound of GFD iterations (Algorithm 1) per fitting problem; the iteration stops earlier on the relative energy change of eq. (12).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeightSearch" command="SetWeightSearch" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Every point (paper)"/>
          <Entry value="1" text="Points of violated conditions"/>
        </EnumerationDomain>
        <Documentation>When moving every control point by its full GFD direction breaks validity, Algorithm 1 (lines 4-7) searches the largest weight τ_i of every point, re-certifying all elements around it. "Points of violated conditions" searches only the points of the elements (or sub-grids) the full move breaks and keeps τ_i = 1 elsewhere; the Armijo step still backtracks until the combined move is valid, so validity is kept either way.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Trivariate Splines: All Filters" />
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="SurfaceFit" class="vtkSurfaceFit" label="Surface Fit">
      <Documentation short_help="Fits the 24 block faces with B-spline surfaces by the GFD algorithm (eq.">Fits the 24 block faces with B-spline surfaces by the GFD algorithm (eq. 20: fitting + cone-aperture + orthogonality terms; Proposition 2 and corner compatibility constraints, boundary curves fixed). Output blocks: Solids (the 7 control nets) and Partition, whose point data BoundaryDistance is each outer vertex's distance to these solids and FitError each vertex's distance |H(u_i) − V_i| from its point of the solids (colour by them to see where they miss the input).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkMultiBlockDataSet"/></DataTypeDomain>
        <Documentation>The CurveFit output.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LambdaS" command="SetLambdaS" number_of_elements="1" default_values="0.0001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>λs of eq. (20): weight of the cone-aperture energies E_u + E_v.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MuS" command="SetMuS" number_of_elements="1" default_values="0.0001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>μs of eq. (20): weight of the orthogonality energy E_uv of the two cone axes; E_fit gets 1 − λs − μs.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ParameterCorrection" command="SetParameterCorrection" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Rounds of parameter correction (beyond the paper; Hoschek 1988): after the fit, the parameters of the face's data points move to their foot points on the fitted surface, and the surface is fitted again from there; only where the foot point lies within CorrectionReach of the data's extent (farther, the fit misses a feature and its foot point means nothing). The fit then follows the shape instead of where the partition's map put each vertex along it, which matters where that map crowds a feature. 0: the partition's parameters, as in the paper.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CorrectionReach" command="SetCorrectionReach" number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="1"/>
        <Documentation>Beyond the paper, with ParameterCorrection: the farthest foot point that moves its data point's parameters, as a share of the bounding-box diagonal of the face's data. Farther, the fit misses a feature (a fin, a finger), and the foot point is no better a parameter than the map's. 1: every foot point.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Validity" command="SetValidity" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (Propositions 1-3)"/>
          <Entry value="1" text="Certified (Bernstein coefficients of det J)"/>
        </EnumerationDomain>
        <Documentation>Validity constraint kept by every GFD move: the paper's sufficient conditions (Propositions 1-3 on every sub-grid) or the exact certificate (det J &gt; 0 proven from the Bernstein coefficients of det J on every Bézier element the move touches).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="300" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Upper bound of GFD iterations (Algorithm 1) per fitting problem; the iteration stops earlier on the relative energy change of eq. (12).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeightSearch" command="SetWeightSearch" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Every point (paper)"/>
          <Entry value="1" text="Points of violated conditions"/>
        </EnumerationDomain>
        <Documentation>When moving every control point by its full GFD direction breaks validity, Algorithm 1 (lines 4-7) searches the largest weight τ_i of every point, re-certifying all elements around it. "Points of violated conditions" searches only the points of the elements (or sub-grids) the full move breaks and keeps τ_i = 1 elsewhere; the Armijo step still backtracks until the combined move is valid, so validity is kept either way.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Trivariate Splines: All Filters" />
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TBSFit" class="vtkTBSFit" label="TBS Fit">
      <Documentation short_help="Fits the 7 trivariate B-spline solids to the inner vertices of their sub-volumes by the GFD algorithm (eq.">Fits the 7 trivariate B-spline solids to the inner vertices of their sub-volumes by the GFD algorithm (eq. 24: fitting + cone-aperture + orthogonality terms; validity constraint, boundary surfaces fixed). Output blocks: Solids (the 7 control nets) and Partition, whose point data BoundaryDistance is each outer vertex's distance to these solids and FitError each vertex's distance |H(u_i) − V_i| from its point of the solids (colour by them to see where they miss the input).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkMultiBlockDataSet"/></DataTypeDomain>
        <Documentation>The SurfaceFit output.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LambdaH" command="SetLambdaH" number_of_elements="1" default_values="0.0001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>λh of eq. (24): weight of the cone-aperture energies E_u + E_v + E_w.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MuH" command="SetMuH" number_of_elements="1" default_values="0.0001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>μh of eq. (24): weight of the orthogonality energies E_uv + E_vw + E_uw; E_fit gets 1 − λh − μh.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SurfaceRefit" command="SetSurfaceRefit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Beyond the paper: SurfaceFit moves each face only as far as the solids stay valid with the interior still as sampled, so a face whose fit that held (its GFD found no feasible descent step; field data HeldFaces) stops short of its data. With this on, after the 7 solids are fitted those faces are fitted again against the fitted interior (with SurfaceFit's λs, μs and parameter correction, from the map's parameters, and this filter's validity and iterations), then the solids holding their inner control points; HeldFaces then lists the faces still held. Nothing is refitted where no face was held. Off: the paper's single pass of each stage.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Validity" command="SetValidity" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (Propositions 1-3)"/>
          <Entry value="1" text="Certified (Bernstein coefficients of det J)"/>
        </EnumerationDomain>
        <Documentation>Validity constraint kept by every GFD move: the paper's sufficient conditions (Propositions 1-3 on every sub-grid) or the exact certificate (det J &gt; 0 proven from the Bernstein coefficients of det J on every Bézier element the move touches).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="300" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Upper bound of GFD iterations (Algorithm 1) per fitting problem; the iteration stops earlier on the relative energy change of eq. (12).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeightSearch" command="SetWeightSearch" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Every point (paper)"/>
          <Entry value="1" text="Points of violated conditions"/>
        </EnumerationDomain>
        <Documentation>When moving every control point by its full GFD direction breaks validity, Algorithm 1 (lines 4-7) searches the largest weight τ_i of every point, re-certifying all elements around it. "Points of violated conditions" searches only the points of the elements (or sub-grids) the full move breaks and keeps τ_i = 1 elsewhere; the Armijo step still backtracks until the combined move is valid, so validity is kept either way.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Trivariate Splines: All Filters" />
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="SmoothFair" class="vtkSmoothFair" label="Smooth Fair">
      <Documentation short_help="Improves the smoothness between adjacent solids (unit cross-interface difference vectors made parallel, Proposition 4) and the fairness of each solid (thin-plate energy of second derivatives) by the GFD algorithm (eq.">Improves the smoothness between adjacent solids (unit cross-interface difference vectors made parallel, Proposition 4) and the fairness of each solid (thin-plate energy of second derivatives) by the GFD algorithm (eq. 25), keeping validity and the boundaries. Output blocks: Solids (the 7 control nets) and Partition, whose point data BoundaryDistance is each outer vertex's distance to these solids and FitError each vertex's distance |H(u_i) − V_i| from its point of the solids (colour by them to see where they miss the input).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkMultiBlockDataSet"/></DataTypeDomain>
        <Documentation>The TBSFit output.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LambdaF" command="SetLambdaF" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>λf of eq. (25): weight of the fairness energy E_fair against the smoothness energy E_smooth (weight 1 − λf).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="JacobianTarget" command="SetJacobianTarget" number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Beyond the paper: after eq. (25), a quality pass raises the scaled Jacobian wherever it is below this target. It minimizes a barrier on the scaled Jacobian at 4 samples per knot span and direction, plus the distance of the control points from where eq. (25) left them, with the GFD algorithm. It moves every control point off the outer boundary: the interior, the inner faces and curves (the pillow edges and the core corners, which fix det J at the block corners). The validity constraint holds after every move. 0: no pass, which is the paper's result.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="JacobianMovesBoundary" command="SetJacobianMovesBoundary" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Beyond the paper: the quality pass also moves the outer control points, except the 8 outer cube corners, held to the surface by SurfaceHold. A patch corner near 180° or a sheared outer face limits the scaled Jacobian there, whatever the inner points do. Off: the outer boundary stays as SurfaceFit left it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SurfaceHold" command="SetSurfaceHold" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Beyond the paper, with JacobianMovesBoundary: the weight of the outer surface's displacement along its normals (at 4 Gauss points per knot span and direction) in the quality pass. The outer control points then move freely, and this term keeps the surface where SurfaceFit left it: a shift of the whole boundary by one control-net edge costs this weight, against a mean barrier. 0: the outer points slide in their tangent planes instead. Those straight moves leave a curved surface outwards, so the volume grows.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Validity" command="SetValidity" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (Propositions 1-3)"/>
          <Entry value="1" text="Certified (Bernstein coefficients of det J)"/>
        </EnumerationDomain>
        <Documentation>Validity constraint kept by every GFD move: the paper's sufficient conditions (Propositions 1-3 on every sub-grid) or the exact certificate (det J &gt; 0 proven from the Bernstein coefficients of det J on every Bézier element the move touches).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="300" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Upper bound of GFD iterations (Algorithm 1) per fitting problem; the iteration stops earlier on the relative energy change of eq. (12).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeightSearch" command="SetWeightSearch" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Every point (paper)"/>
          <Entry value="1" text="Points of violated conditions"/>
        </EnumerationDomain>
        <Documentation>When moving every control point by its full GFD direction breaks validity, Algorithm 1 (lines 4-7) searches the largest weight τ_i of every point, re-certifying all elements around it. "Points of violated conditions" searches only the points of the elements (or sub-grids) the full move breaks and keeps τ_i = 1 elsewhere; the Armijo step still backtracks until the combined move is valid, so validity is kept either way.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Trivariate Splines: All Filters" />
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
