<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TetGenMesh" class="vtkTetGenMesh" label="TetGen Mesh">
      <Documentation
        short_help="Tetrahedralizes a closed surface with TetGen after repairing it."
        long_help="Repairs and validates a closed triangle surface and fills it with tetrahedra (TetGen), keeping the surface as the boundary; validates a tet mesh.">
        The first stage of the pillow pipeline. A triangle surface (polygons of a polydata,
        e.g. from .stl, .ply, .obj, .vtp) is repaired when Repair is on: duplicated vertices
        are merged (texture seams, triangle soups), triangles with a repeated vertex and
        duplicated triangles are dropped, the triangles are oriented consistently and outward,
        edges shorter than ShortEdgeShare of the mean edge length are collapsed (off by default), a surface full of needle triangles is relaxed tangentially on itself, and triangle pairs that cross each other are separated by smoothing their vertices and
        a few rings around them. The surface must then be closed, manifold, one connected
        component and of genus 0; TetGen fills it with quality tetrahedra without adding
        points on the boundary, so the mesh boundary is the (repaired) input surface. An
        input that already is a tetrahedral mesh (unstructured grid of tetrahedra) is
        validated instead: no NaN coordinates, inverted or flat tets, one component, a
        manifold genus-0 boundary without cavities; a mesh whose tets are all negatively
        oriented is flipped, unused points are dropped and point data is kept. What was
        repaired is printed to the output window and stored in the field data InputNotes;
        a bad input gives one error line naming the problem and an empty output.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          A closed triangle surface (polydata) to tetrahedralize, or a tetrahedral mesh
          (unstructured grid) to validate.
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
          Optional, with a surface input: its triangles (same point coordinates) with a cell
          array PatchId. The labels follow the repairs and the relaxation to the Boundary
          output, which then matches the mesh: connect it to PillowPartition's Patches.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="MaxRadiusEdgeRatio" command="SetMaxRadiusEdgeRatio"
        number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Quality bound of TetGen (switch -q): the largest allowed ratio of a tet's
          circumradius to its shortest edge. Smaller values give better shaped but more tets;
          0 turns quality refinement off, values between 0 and 1 are refused (TetGen need
          not terminate there).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinDihedralAngle" command="SetMinDihedralAngle"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="18" />
        <Documentation>
          Smallest allowed dihedral angle in degrees (TetGen -q ratio/angle), used with the
          quality bound; at most 18, larger bounds can keep TetGen refining forever. 0 leaves
          TetGen's default.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxVolume" command="SetMaxVolume" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Largest allowed tet volume (TetGen -a), in the units of the input cubed. 0 chooses it
          from the surface: the enclosed volume divided by the larger of a quarter of the
          triangle count and 20000, so coarse surfaces still get a fine inside.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShortEdgeShare" command="SetShortEdgeShare" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>
          With Repair on: edges shorter than this share of the mean edge length are collapsed to
          their midpoints before meshing, where the surface stays a manifold of the same
          topology and no triangle round them turns by more than 60 degrees. Such needles (as
          marching cubes leaves them) mesh into tets 1e-11 of the mean volume, which no cube map
          keeps positive in double precision. 0 (default): kept, as meshed surfaces rarely have
          them; about 0.05 mends the cube map of some marching-cubes surfaces and spoils that of
          others, so it is not the default.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SurfaceRelaxation" command="SetSurfaceRelaxation"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Never" />
          <Entry value="1" text="Where needles" />
          <Entry value="2" text="Always" />
        </EnumerationDomain>
        <Documentation>
          With Repair on: each vertex moves in turn towards the centroid of its triangles in its
          tangent plane and back onto the input surface (10 sweeps; no move may lower the worst
          shape round it or flip a triangle), so the triangles get even and the surface keeps
          its geometry. Where needles (default): only when more than 1% of the triangles have a
          shape below 0.05 (4 sqrt(3) area over the summed squared edges), as marching cubes
          leaves them; their tets are too thin for the cube map. Surfaces with fewer mesh as
          given. Creases are not kept: a relaxed vertex may slide across one.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Repair" command="SetRepair" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Repair the surface before meshing (merge duplicated vertices, drop degenerate and
          duplicated triangles, orient outward, smooth away self-intersections). Off: only
          check it and refuse any defect.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Boundary" index="1" />
      <Hints>
        <ShowInMenu category="Trivariate Splines: All Filters" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
