<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PillowPartition" class="vtkPillowPartition" label="Pillow Partition">
      <Documentation
        short_help="Cube parameterization of a tet mesh and its pillow partition into 7 sub-volumes."
        long_help="Maps a genus-0 tet mesh onto the unit cube and cuts it into the core and six frusta of the pillowed cube (paper §5.1).">
        The boundary is segmented into six patches (automatically, or by the PatchId cell
        array of the optional Patches input), mapped onto the cube faces (chord length on the
        12 patch-boundary curves, mean-value maps on the patches), the interior by a discrete
        harmonic map, untangled where the harmonic map folds. The mesh is then cut along the
        core faces and the 12 diagonal faces of the pillowed cube. Output 0: the 7 blocks
        (Core, -X, +X, -Y, +Y, -Z, +Z) with point data BlockCoords and CubeCoords. Output 1:
        the parameterized tet mesh with point data CubeCoords. Output 2: the boundary surface
        with cell data PatchId (edit it and connect it to Patches to change the segmentation).
      </Documentation>

      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          A tet mesh of one genus-0 solid (only VTK_TETRA cells), e.g. the output of TetGenMesh.
        </Documentation>
      </InputProperty>

      <InputProperty name="Patches" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1" />
        <Documentation>
          Optional: the mesh's boundary triangles (same point coordinates) with a cell array
          PatchId in 0..5 (-X, +X, -Y, +Y, -Z, +Z) giving six disk-like patches meeting like the
          faces of a cube. Without it the boundary is segmented automatically.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <IntVectorProperty name="SegmentationMethod" command="SetSegmentationMethod"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Normal labels" />
          <Entry value="2" text="Cut graph" />
        </EnumerationDomain>
        <Documentation>
          How the boundary is split into six patches when no Patches input is given. Automatic:
          polycube-like labelling of the normals, and the cut-graph construction when that
          cannot be cleaned into six cube-like disks. Normal labels / Cut graph: only that one.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RelocateCorners" command="SetRelocateCorners"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Never" />
          <Entry value="1" text="Always" />
          <Entry value="2" text="Auto" />
        </EnumerationDomain>
        <Documentation>
          Automatic segmentation: slide patch corners along a patch curve where the three
          curves leave into one half-plane (a patch angle over 150° at the scale of a control
          point spacing) or where two corners sit close together (a curve under 0.3 of the mean
          of its parallel curves): no valid solid starts there. Auto (as `pillow run`): relocated,
          and as labelled where the partition fails with them relocated (field data
          CornersRelocated says which was kept). Never: the corners as labelled; try it when
          CurveFit reports no valid initial solids (PillowStart, as `pillow run`, retries so by
          itself).
          Field data WidestCornerAngles: per cube corner, its widest patch angle (degrees).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ChooseSegmentation" command="SetChooseSegmentation"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Automatic segmentation: where the first segmentation's harmonic map crushes over 5% of
          the volume (tets left with under 1/1000 of their share of the cube), measure every
          segmentation the automatic construction can make and keep the least crushed, if it
          crushes under two thirds as much and its untangling leaves no more tets inverted (a
          bulb on a neck held by one patch, like a head, decays to a sheet in the
          harmonic map and the solids miss it). Field data
          SegmentationMethod, SegmentationCandidate (0: the first), SegmentationCandidates,
          CrushedShareFirst, CrushedShare. Off: the first segmentation, as before.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SplitConstrainedEdges" command="SetSplitConstrainedEdges"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Split at their midpoints the edges no valid cube map can have: inner edges with both
          ends on one boundary patch, patch edges with both ends on one patch-boundary curve,
          and the inner face of cap tets (three boundary faces) that the boundary map makes
          flat. Off: the mesh as
          given (such meshes keep flat or inverted tets and fail).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SlideBoundary" command="SetSlideBoundary"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Let untangling slide boundary vertices within their cube face and patch-curve
          vertices along their cube edge (corners stay, no boundary triangle flips). Off: the
          boundary map stays as mapped (ref. [20]); concave patch curves then often keep
          inverted tets.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GlobalUntangle" command="SetGlobalUntangle"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Where local untangling leaves tets inverted, untangle all free vertices at once
          (foldover-free map of Garanzha et al. 2021, the physical tets as reference shapes),
          before any refinement round. Needed where the boundary map squeezes a long arm into
          a sliver of one cube face. Off: local untangling and refinement only.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RefineRounds" command="SetRefineRounds"
        number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="50" />
        <Documentation>
          Where untangling stalls, split the inner edges of the tets left inverted (their
          midpoints are free) and untangle again, at most this many rounds. 0: untangle once.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PersistentUntangle" command="SetPersistentUntangle"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Where untangling and refinement leave tets inverted, run them all again, keeping each
          untangling's state with the fewest inverted tets (the regularized energy lets tets
          cross on the way down) and refining on through a round that leaves a few more than the
          best. Kept if it leaves fewer. Off: the first run's result.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SnapToCutPlanes" command="SetSnapToCutPlanes"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Never" />
          <Entry value="1" text="Where BlockCoords fold" />
          <Entry value="2" text="Always" />
        </EnumerationDomain>
        <Documentation>
          Move the vertices within a fifth of their shortest edge of a pillow cut plane onto it
          before the cut (cube coordinates only), so the cut makes no sliver for the
          non-affine frustum maps to fold. Never: the cut as the cube map gives it (the
          paper's). Where BlockCoords fold: cut again snapped where the first cut leaves
          BlockCoords folded, kept if fewer stay folded.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="StretchRounds" command="SetStretchRounds"
        number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Rounds of stretch-minimizing reweighting (Yoshizawa et al. 2004) of each patch's
          mean-value map onto its cube face, kept while the L2 stretch falls: spreads
          protrusions (fingers, wings) the mean-value map crowds into a corner of the face,
          so the solids' knot spans cover them. Where the untangling then leaves tets
          inverted, the mean-value map is tried and kept if it leaves fewer (field data
          MeanValueFallback). 0: the mean-value map (ref. [20]).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DistortionIterations" command="SetDistortionIterations"
        number_of_elements="1" default_values="300" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100000" />
        <Documentation>
          L-BFGS iterations lowering the distortion of the untangled map: all free vertices at
          once (the boundary sliding as in untangling), the shape + volume energy of Garanzha
          et al. 2021 against the physical tets, the map kept valid throughout (a barrier).
          Gives protrusions (fingers, wings), which the harmonic map squeezes exponentially,
          their share of the parameter volume. Only where the harmonic map crushes at least
          DistortionAbove of the volume. 0: the harmonic map (ref. [20]) as untangled.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DistortionAbove" command="SetDistortionAbove"
        number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Lower the distortion only where the harmonic map crushes at least this share of the
          volume (tets left with under 1/1000 of their share of the cube, field data
          CrushedShareKept for the boundary map kept): protrusions. Maps that crush less are kept as untangled, which costs
          nothing (lowering a large mesh's map can take minutes). 0: every map.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxUntangleSweeps" command="SetMaxUntangleSweeps"
        number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          How many sweeps over the vertices of inverted tets the untangler may make to remove the
          folds of the harmonic map (regularized mean-ratio energy of Escobar et al.).
        </Documentation>
      </IntVectorProperty>

      <OutputPort name="Blocks" index="0" />
      <OutputPort name="Parameterized Mesh" index="1" />
      <OutputPort name="Patches" index="2" />
      <Hints>
        <ShowInMenu category="Trivariate Splines: All Filters" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
