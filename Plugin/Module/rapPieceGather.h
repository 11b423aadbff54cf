// Parallel runs (pvbatch, pvserver under MPI): the RAP filters solve global
// problems (field propagation, motion signs, regions) that must see the whole
// surface; two halves solved apart disagree. Until the solves are distributed
// (see the README's "In ParaView"), each RAP filter of the plugin gathers its
// inputs' pieces on rank 0, runs there on the whole surface and leaves the
// other ranks' outputs empty. The limit: rank 0 must hold the whole surface
// and its solves.
//
// Pieces that carry global point and cell ids (ParaView's Generate Global Ids
// before the data is split) are put back together in global-id order, so rank
// 0 sees exactly the surface a serial run sees and computes exactly the same
// result; pieces without them are appended and their coincident points merged.
#ifndef rapPieceGather_h
#define rapPieceGather_h

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <vector> // for std::vector

class vtkDataObject;
class vtkInformationVector;
class vtkPolyData;

namespace rap
{
namespace pv
{

/**
 * While it lives, the polydata on every input port of an algorithm is the
 * whole data gathered from all ranks (on rank 0) or empty (other ranks); at
 * destruction the pipeline's own pieces are put back. In a serial run it
 * changes nothing.
 */
class GatheredInputs
{
public:
  GatheredInputs(vtkInformationVector** inputVector, int numberOfPorts);
  ~GatheredInputs();
  GatheredInputs(const GatheredInputs&) = delete;
  GatheredInputs& operator=(const GatheredInputs&) = delete;

  /** True where the algorithm should run: rank 0, or every rank of a serial run. */
  bool RunsHere() const { return this->Root; }

private:
  struct Swap
  {
    vtkInformationVector* Vector;
    int Connection;
    vtkSmartPointer<vtkDataObject> Local;
    vtkSmartPointer<vtkDataObject> Whole;
  };
  std::vector<Swap> Swaps;
  bool Root = true;
};

/** The pieces as one polydata (global-id order where the pieces have global ids). */
vtkSmartPointer<vtkPolyData> MergePieces(const std::vector<vtkSmartPointer<vtkDataObject>>& pieces);

}
}

#endif
