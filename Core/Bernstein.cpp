#include "Bernstein.h"

namespace pillow
{

namespace
{
int flat(const std::array<int, 3>& p, int a, int b, int c)
{
  return a + (p[0] + 1) * (b + (p[1] + 1) * c);
}

// de Casteljau on one row sequence, in place: returns the value; fills left/right if given.
void casteljau(Eigen::MatrixXd& q, double t, Eigen::MatrixXd* left, Eigen::MatrixXd* right)
{
  const int n = static_cast<int>(q.rows()) - 1;
  if (left)
    left->row(0) = q.row(0);
  if (right)
    right->row(n) = q.row(n);
  for (int r = 1; r <= n; ++r)
  {
    for (int i = 0; i + r <= n; ++i)
      q.row(i) = (1.0 - t) * q.row(i) + t * q.row(i + 1);
    if (left)
      left->row(r) = q.row(0);
    if (right)
      right->row(n - r) = q.row(n - r);
  }
}
} // namespace

Eigen::RowVectorXd evaluateBernstein3(const Eigen::MatrixXd& coefs, const std::array<int, 3>& p,
  const Eigen::Vector3d& s)
{
  const Eigen::Index dim = coefs.cols();
  Eigen::MatrixXd plane((p[1] + 1) * (p[2] + 1), dim);
  Eigen::MatrixXd line(p[0] + 1, dim);
  for (int c = 0; c <= p[2]; ++c)
    for (int b = 0; b <= p[1]; ++b)
    {
      for (int a = 0; a <= p[0]; ++a)
        line.row(a) = coefs.row(flat(p, a, b, c));
      casteljau(line, s[0], nullptr, nullptr);
      plane.row(b + (p[1] + 1) * c) = line.row(0);
    }
  Eigen::MatrixXd col(p[2] + 1, dim);
  Eigen::MatrixXd l2(p[1] + 1, dim);
  for (int c = 0; c <= p[2]; ++c)
  {
    for (int b = 0; b <= p[1]; ++b)
      l2.row(b) = plane.row(b + (p[1] + 1) * c);
    casteljau(l2, s[1], nullptr, nullptr);
    col.row(c) = l2.row(0);
  }
  casteljau(col, s[2], nullptr, nullptr);
  return col.row(0);
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> subdivideBernstein3(const Eigen::MatrixXd& coefs,
  const std::array<int, 3>& p, int dir, double t)
{
  Eigen::MatrixXd L(coefs.rows(), coefs.cols()), R(coefs.rows(), coefs.cols());
  const int n = p[dir];
  Eigen::MatrixXd q(n + 1, coefs.cols()), ql(n + 1, coefs.cols()), qr(n + 1, coefs.cols());
  const int a = (dir + 1) % 3, b = (dir + 2) % 3;
  std::array<int, 3> ijk;
  for (int jb = 0; jb <= p[b]; ++jb)
    for (int ja = 0; ja <= p[a]; ++ja)
    {
      ijk[a] = ja;
      ijk[b] = jb;
      for (int i = 0; i <= n; ++i)
      {
        ijk[dir] = i;
        q.row(i) = coefs.row(flat(p, ijk[0], ijk[1], ijk[2]));
      }
      casteljau(q, t, &ql, &qr);
      for (int i = 0; i <= n; ++i)
      {
        ijk[dir] = i;
        L.row(flat(p, ijk[0], ijk[1], ijk[2])) = ql.row(i);
        R.row(flat(p, ijk[0], ijk[1], ijk[2])) = qr.row(i);
      }
    }
  return { L, R };
}

} // namespace pillow
