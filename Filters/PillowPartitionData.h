// The pillow partition in a VTK pipeline: a vtkMultiBlockDataSet of the 7 sub-volume tet meshes
// (blocks "Core", "-X", "+X", "-Y", "+Y", "-Z", "+Z") with point data BlockCoords and CubeCoords.
#pragma once

#include "partition/PillowPartition.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkDataObject;
class vtkMultiBlockDataSet;

namespace pillow
{
namespace vtk
{

/// Block names in block order (PillowLayout.h).
const char* pillowBlockName(int block);

/// One block per sub-volume, named as the pillow's for 7 (pillowBlockName), "Block <b>" for the
/// blocks of a larger layout.
vtkSmartPointer<vtkMultiBlockDataSet> partitionToVTK(const PillowPartitionResult& partition);

/// Reads the 7 blocks back (tets only); false with a reason when the data is not a partition.
bool partitionFromVTK(vtkDataObject* data, PillowPartitionResult& partition, std::string& error);

} // namespace vtk
} // namespace pillow
