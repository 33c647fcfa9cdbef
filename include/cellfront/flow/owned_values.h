// Copies between Trilinos vectors of the same dofs with other layouts (owned
// and ghosted) without building an Epetra_Import each time.

#ifndef cellfront_flow_owned_values_h
#define cellfront_flow_owned_values_h

#include <deal.II/base/exceptions.h>
#include <deal.II/base/index_set.h>

#include <deal.II/lac/trilinos_vector.h>

#include <algorithm>
#include <memory>

#include <Epetra_Import.h>

namespace cellfront
{
  namespace flow
  {
    /// dst = the values of src (with ghosts or without) at dst's locally
    /// owned dofs, for a dst that stores only those (a Trilinos vector
    /// without ghosts, or a deal.II vector's owned part). A ghosted vector's
    /// map lists the relevant dofs sorted, so a contiguous owned range is
    /// one contiguous run of its local values. Assigning a ghosted vector to
    /// an owned one instead builds an Epetra_Import, which communicates,
    /// every time.
    template <typename OwnedVector>
    void
    copy_owned_values(const dealii::TrilinosWrappers::MPI::Vector &src,
                      OwnedVector                                 &dst)
    {
      using GlobalIndex            = dealii::TrilinosWrappers::types::int_type;
      const dealii::IndexSet owned = dst.locally_owned_elements();
      const std::size_t      n     = owned.n_elements();
      AssertDimension(dst.locally_owned_size(), n);
      if (n == 0)
        return;
      const Epetra_BlockMap &map = src.trilinos_vector().Map();
      const int              first
        = map.LID(static_cast<GlobalIndex>(owned.nth_index_in_set(0)));
      AssertThrow(
        owned.is_contiguous() && first >= 0
          && static_cast<std::size_t>(first) + n
               <= static_cast<std::size_t>(map.NumMyElements())
          && map.GID(first + static_cast<int>(n) - 1)
               == static_cast<GlobalIndex>(owned.nth_index_in_set(n - 1)),
        dealii::ExcMessage("copy_owned_values(): the owned dofs are not one "
                           "contiguous run of the vector's local values."));
      const double *values = src.trilinos_vector()[0] + first;
      std::copy(values, values + n, dst.begin());
    }



    /// dst = src for vectors of the same dofs in other layouts (owned to
    /// ghosted), with one Epetra_Import kept while the two layouts stay:
    /// TrilinosWrappers' assignment builds one (its remote ids found by
    /// communication, its lookups hashed) at every call. The layouts are
    /// compared by Epetra's SameAs(), immediate for maps that share their
    /// data (copies of one vector).
    class CachedImport
    {
    public:
      void
      copy(const dealii::TrilinosWrappers::MPI::Vector &src,
           dealii::TrilinosWrappers::MPI::Vector       &dst)
      {
        const Epetra_BlockMap &source = src.trilinos_vector().Map();
        const Epetra_BlockMap &target = dst.trilinos_vector().Map();
        if (source.SameAs(target))
          {
            dst = src;
            return;
          }
        if (!import || !import->SourceMap().SameAs(source)
            || !import->TargetMap().SameAs(target))
          {
            import = std::make_shared<const Epetra_Import>(target, source);
            ++builds;
          }
        const int error = dst.trilinos_vector().Import(src.trilinos_vector(),
                                                       *import,
                                                       Insert);
        AssertThrow(error == 0, dealii::ExcTrilinosError(error));
      }

      /// How many imports copy() has built.
      unsigned int
      n_builds() const
      {
        return builds;
      }

    private:
      /// Shared by copies (a saved state): an import is not changed.
      std::shared_ptr<const Epetra_Import> import;
      unsigned int                         builds = 0;
    };
  } // namespace flow
} // namespace cellfront

#endif
