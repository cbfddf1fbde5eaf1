#pragma once
// Exceptions of the EMT engine. The solver never fails silently: a singular or
// ill-conditioned matrix, or a non-finite solution, stops the run with what and where.

#include <stdexcept>
#include <string>

namespace nmg::emt {

/// Base of every numerical failure of the solver.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The system matrix is singular (KLU found a zero pivot), e.g. a floating node.
class SingularMatrixError : public SolverError {
 public:
  using SolverError::SolverError;
};

/// The factorization succeeded but its reciprocal condition estimate is below the threshold.
class IllConditionedMatrixError : public SolverError {
 public:
  using SolverError::SolverError;
};

/// The solution of a step holds a NaN or an infinity.
class NonFiniteSolutionError : public SolverError {
 public:
  using SolverError::SolverError;
};

}  // namespace nmg::emt
