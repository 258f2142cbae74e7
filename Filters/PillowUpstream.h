// One error per failure in a chain of the plugin's filters. A filter that fails reports its
// error and empties its outputs; each stage below it would report once more that its input is
// not what it needs. So every empty output of these filters carries field data "PillowEmpty"
// (markEmptyOutputs, after each run), and a filter whose input carries it empties its outputs
// too and says nothing (passEmptyInput): the first error, which names the cause, stays alone.
// An empty input from anywhere else (a reader, a user's source) is still an error.
#pragma once

class vtkAlgorithm;
class vtkInformationVector;

namespace pillow
{
namespace vtk
{

/// In a filter's constructor: after each of its runs (EndEvent), its empty outputs are marked.
void markEmptyOutputs(vtkAlgorithm* filter);

/// At the top of RequestData: true (outputs emptied) where an input is a marked empty output
/// of a stage above; the filter then returns 1 without an error.
bool passEmptyInput(vtkAlgorithm* filter, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector);

} // namespace vtk
} // namespace pillow
