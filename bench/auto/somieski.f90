!----------------------------------------------------------------------
! somieski.f90: the Somieski 1997 nose-gear model (docs/model.md s. 1) for
! AUTO-07p, to benchmark `shimmy continue` (bench/continue.sh).
!
! U = (psi, psi_dot, y1); PAR(1) = V [m/s], PAR(2) = k [N m s/rad],
! PAR(11) = period (AUTO's). The other parameters are the nominal ones of
! Table 1 (kappa = -0.15 a^2 cFa Fz = -270). The tyre laws exactly as in
! docs/model.md: alpha = atan(y1/sigma); Fy = cFa Fz sat_delta(alpha), a linear
! saturation at delta = 5 deg; Mz = cMa Fz (ag/pi) sin(pi alpha/ag) for
! |alpha| <= ag = 10 deg, else 0. The right-hand side is continuous with
! kinks at |alpha| = delta and |alpha| = ag: AUTO's orthogonal collocation
! (piecewise polynomials on a mesh that knows nothing of the kinks) resolves
! them only approximately, with an error that falls with the mesh (NTST)
! more slowly than on smooth problems.
!----------------------------------------------------------------------
SUBROUTINE FUNC(NDIM,U,ICP,PAR,IJAC,F,DFDU,DFDP)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM, ICP(*), IJAC
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(OUT) :: F(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: DFDU(NDIM,NDIM), DFDP(NDIM,*)
  DOUBLE PRECISION, PARAMETER :: PI = 3.14159265358979323846D0
  DOUBLE PRECISION, PARAMETER :: A = 0.1D0, E = 0.1D0, IZ = 1.0D0, FZ = 9000.0D0
  DOUBLE PRECISION, PARAMETER :: C = -1.0D5, CFA = 20.0D0, CMA = -2.0D0
  DOUBLE PRECISION, PARAMETER :: KAPPA = -0.15D0 * A * A * CFA * FZ, SIGMA = 0.3D0
  DOUBLE PRECISION, PARAMETER :: DELTA = 5.0D0 * PI / 180.0D0, AG = 10.0D0 * PI / 180.0D0
  DOUBLE PRECISION V, K, ALPHA, FY, MZ, M
  V = PAR(1)
  K = PAR(2)
  ALPHA = ATAN(U(3) / SIGMA)
  IF (ABS(ALPHA) <= DELTA) THEN
    FY = CFA * FZ * ALPHA
  ELSE
    FY = CFA * FZ * SIGN(DELTA, ALPHA)
  END IF
  IF (ABS(ALPHA) <= AG) THEN
    MZ = CMA * FZ * (AG / PI) * SIN(PI * ALPHA / AG)
  ELSE
    MZ = 0.0D0
  END IF
  M = C * U(1) + (K + KAPPA / V) * U(2) + MZ - E * FY
  F(1) = U(2)
  F(2) = M / IZ
  F(3) = V * U(1) + (E - A) * U(2) - (V / SIGMA) * U(3)
END SUBROUTINE FUNC

SUBROUTINE STPNT(NDIM,U,PAR,T)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(INOUT) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(IN) :: T
  U(1) = 0.0D0
  U(2) = 0.0D0
  U(3) = 0.0D0
  PAR(1) = 5.0D0
  PAR(2) = -10.0D0
END SUBROUTINE STPNT

SUBROUTINE BCND
END SUBROUTINE BCND
SUBROUTINE ICND
END SUBROUTINE ICND
SUBROUTINE FOPT
END SUBROUTINE FOPT
SUBROUTINE PVLS
END SUBROUTINE PVLS
