#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace cellfront
{
  /**
   * A minimal binary archive for the serial state of a checkpoint: numbers
   * byte for byte (so a restored double is the saved one, bit for bit),
   * strings, vectors, pairs, points and tensors, and every class with a
   * member `template <class Archive> void serialize(Archive &ar)` that
   * calls `ar(member, ...)` on its members. The same serialize() both writes
   * (OutArchive) and reads (InArchive); `Archive::is_loading` tells them
   * apart. Files are only read back by the same program on the same kind of
   * machine (no byte-order conversion).
   */
  class OutArchive
  {
  public:
    static constexpr bool is_loading = false;

    explicit OutArchive(std::ostream &out)
      : out(out)
    {}

    template <typename... T>
    void
    operator()(T &...x);

    void
    bytes(void *data, const std::size_t n)
    {
      out.write(static_cast<const char *>(data), n);
    }

  private:
    std::ostream &out;
  };



  class InArchive
  {
  public:
    static constexpr bool is_loading = true;

    explicit InArchive(std::istream &in)
      : in(in)
    {}

    template <typename... T>
    void
    operator()(T &...x);

    void
    bytes(void *data, const std::size_t n)
    {
      in.read(static_cast<char *>(data), n);
      if (!in)
        throw std::runtime_error("the checkpoint's state file is truncated "
                                 "or does not belong to this scene.");
    }

  private:
    std::istream &in;
  };



  namespace internal
  {
    template <class Archive, typename T>
    void
    archive_item(Archive &ar, T &x);
    template <class Archive>
    void
    archive_item(Archive &ar, std::string &s);
    template <class Archive, typename T>
    void
    archive_item(Archive &ar, std::vector<T> &v);
    template <class Archive, typename A, typename B>
    void
    archive_item(Archive &ar, std::pair<A, B> &p);
    template <class Archive, int dim>
    void
    archive_item(Archive &ar, dealii::Point<dim> &p);
    template <class Archive, int dim>
    void
    archive_item(Archive &ar, dealii::Tensor<1, dim> &t);

    template <class Archive, typename T>
    void
    archive_item(Archive &ar, T &x)
    {
      if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
        ar.bytes(&x, sizeof(T));
      else
        x.serialize(ar);
    }

    template <class Archive>
    void
    archive_item(Archive &ar, std::string &s)
    {
      std::uint64_t n = s.size();
      ar.bytes(&n, sizeof(n));
      if (Archive::is_loading)
        s.resize(n);
      if (n > 0)
        ar.bytes(&s[0], n);
    }

    template <class Archive, typename T>
    void
    archive_item(Archive &ar, std::vector<T> &v)
    {
      static_assert(!std::is_same_v<T, bool>, "no std::vector<bool>");
      std::uint64_t n = v.size();
      ar.bytes(&n, sizeof(n));
      if (Archive::is_loading)
        v.resize(n);
      for (auto &x : v)
        archive_item(ar, x);
    }

    template <class Archive, typename A, typename B>
    void
    archive_item(Archive &ar, std::pair<A, B> &p)
    {
      archive_item(ar, p.first);
      archive_item(ar, p.second);
    }

    template <class Archive, int dim>
    void
    archive_item(Archive &ar, dealii::Point<dim> &p)
    {
      for (unsigned int d = 0; d < dim; ++d)
        ar.bytes(&p[d], sizeof(double));
    }

    template <class Archive, int dim>
    void
    archive_item(Archive &ar, dealii::Tensor<1, dim> &t)
    {
      for (unsigned int d = 0; d < dim; ++d)
        ar.bytes(&t[d], sizeof(double));
    }
  } // namespace internal



  template <typename... T>
  void
  OutArchive::operator()(T &...x)
  {
    (internal::archive_item(*this, x), ...);
  }



  template <typename... T>
  void
  InArchive::operator()(T &...x)
  {
    (internal::archive_item(*this, x), ...);
  }
} // namespace cellfront
