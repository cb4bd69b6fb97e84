(*============================================================================*)
(* T35_NEAR: RTRANP35's nearest solution, the port of crates/rho3-t35/src/    *)
(* ik/certify.rs and of the RTRAN rule of trafo.rs (nearest_solution_path,    *)
(* axis_distance, nearer, rtran_all), operation for operation (README.md,     *)
(* "The nearest solution").                                                   *)
(*                                                                            *)
(* "Nearest": the largest machine-axis change after unwrapping to the old     *)
(* values (L-infinity: the axis that takes longest), ties within 1E-9 degrees *)
(* broken by the Euclidean norm. The fast path (IK_LOESEN, Newton from the    *)
(* old axes) is kept when its result is proven the only solution in the box   *)
(* of every solution at most as near (certify.rs: a Newton-Kantorovich bound  *)
(* with an explicit Hessian bound, then a local chart of H); otherwise every  *)
(* solution is computed (T35_ALL) and the nearest taken.                      *)
(*============================================================================*)
UNIT T35_NEAR;

INTERFACE

USES T35, T35_ALL;

TYPE
  TBEWEIS = (BEWEIS_KANTOROVICH,   (* Proof::Kantorovich                     *)
             BEWEIS_LOKAL,         (* Proof::LocalRoot                       *)
             BEWEIS_KEIN);         (* Proof::None                            *)
  TPFAD = (PFAD_SCHNELL,           (* RtranPath::Fast                        *)
           PFAD_LOKAL,             (* RtranPath::LocalRoot                   *)
           PFAD_ALLE);             (* RtranPath::Fallback                    *)
  TABSTAND = RECORD                (* axis_distance: L-INFINITY, EUCLIDEAN   *)
    LINF, L2 :REAL;                (* (RAD)                                  *)
  END;
  (* RTRANP35_ALL: solution K in machine axes (degrees, external axes       *)
  (* copied) and its configuration byte (config.rs Config::to_byte, 0..255) *)
  TALLE_MK = ARRAY [1..MAX_LOESUNGEN] OF REALFELD;
  TALLE_KFG = ARRAY [1..MAX_LOESUNGEN] OF INTEGER;

{$WRITEABLECONST OFF}
CONST
  (* NEAREST_TIE_RAD = 1E-9 * DEG_TO_RAD: two L-infinity distances this     *)
  (* close are a tie, broken by the Euclidean norm                          *)
  NEAREST_TIE_RAD :REAL = 1.7453292519943298E-11;
{$WRITEABLECONST ON}

FUNCTION ACHS_ABSTAND (CONST MK, MK_ALT :TGELENK) :TABSTAND;
FUNCTION NAEHER (CONST A, B :TABSTAND) :BOOLEAN;
FUNCTION PROVE_UNIQUE (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                       CONST ALT :TGELENK; CONST SOL :TIK_LOESUNG;
                       CONST H :TGELENK) :TBEWEIS;
(* trafo.rs nearest_solution_path: the solution of the flange frame ZIEL     *)
(* nearest the old machine axes MK_ALT (RAD; G_ALT their DH values), in      *)
(* machine axes MK (RAD, unwrapped), the IK work ITER (the fast path's outer *)
(* iterations, plus after a fallback the Newton evaluations of every         *)
(* polished root) and the path. Returns 0 or the code 2, 3, 4 or 6.          *)
FUNCTION NAECHSTE_LOESUNG_PFAD (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                                CONST G_ALT, MK_ALT :TGELENK; VAR MK :TGELENK;
                                VAR ITER :INTEGER; VAR PFAD :TPFAD) :INTEGER;
(* The same without the path (trafo.rs nearest_solution): RTRANP35's rule    *)
FUNCTION NAECHSTE_LOESUNG (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                           CONST G_ALT, MK_ALT :TGELENK; VAR MK :TGELENK;
                           VAR ITER :INTEGER) :INTEGER;
(* trafo.rs rtran_all: every solution of the TCP RK, AUS[K] in machine axes  *)
(* (degrees, unwrapped to the old MK_ALT[1..6], external axes copied from   *)
(* RK, elements beyond AXANZ as MK_ALT) and KFG[K] its configuration byte,   *)
(* nearest first by RTRAN's metric. Returns how many (1..MAX_LOESUNGEN), or *)
(* minus the TRANS_ERR code (AUS and KFG untouched). Sets TRANS_ERR (global *)
(* and slot) as RTRANP35 does.                                              *)
FUNCTION RTRANP35_ALL (CONST RK, MK_ALT :REALFELD; VAR AUS :TALLE_MK;
                       VAR KFG :TALLE_KFG; KIN :BYTE) :INTEGER;

IMPLEMENTATION

USES MATH, T35_BERN;    (* T35_ALL gives TAN_R, ATAN_R, FMIN_R *)

{$WRITEABLECONST OFF}
CONST
  A_Z3          :REAL = 1.7320508075688772;   (* ABS(DZ3) <= A_Z3*ABS(DQ): SQRT(3) *)
  B_Z3          :REAL = 5.0;                  (* ABS(DDZ3) <= B_Z3*ABS(DQ)^2       *)
  FD_NOISE_MM   :REAL = 1.0E-10;   (* ROUNDING NOISE OF ONE RESIDUAL (MM)      *)
  RADIUS_SAFETY :REAL = 0.9;       (* SAFETY FACTOR ON THE KANTOROVICH RADIUS  *)
  LOCAL_SPAN    :REAL = 1.6;       (* THE LOCAL CHART SPANS THIS MULTIPLE OF H5 *)
  OTHER_ROOT_SLACK_RAD :REAL = 1.0E-6;   (* SLACK ON ANOTHER ROOT'S ARM ANGLES *)
  SQRT_2_D      :REAL = 1.4142135623730951;
  STERN         :REAL = -0.3333333333333333;  (* -1/3: WHERE G5* SITS          *)
{$WRITEABLECONST ON}

FUNCTION ACOS_R (X :REAL) :REAL;
BEGIN
  ACOS_R := ARCCOS (X);
END;

(*--------------------------------------------------------------------------*)
(* certify.rs                                                               *)
(*--------------------------------------------------------------------------*)

TYPE
  TDREI = ARRAY [1..3] OF REAL;

(* The eigenvalues of a symmetric 3x3 matrix, ascending (the trigonometric  *)
(* solution of the characteristic cubic)                                    *)
FUNCTION SYM3_EIGEN (CONST A :TDREH_MATRIX) :TDREI;
VAR P1, Q, P2, P, DET_B, R, PHI, HI, LO :REAL;
    B :TDREH_MATRIX;
    E :TDREI;
    I, K :INTEGER;
BEGIN
  P1 := A.MAT[1,2]*A.MAT[1,2] + A.MAT[1,3]*A.MAT[1,3] + A.MAT[2,3]*A.MAT[2,3];
  Q := (A.MAT[1,1] + A.MAT[2,2] + A.MAT[3,3])/3.0;
  P2 := (A.MAT[1,1] - Q)*(A.MAT[1,1] - Q) + (A.MAT[2,2] - Q)*(A.MAT[2,2] - Q)
        + (A.MAT[3,3] - Q)*(A.MAT[3,3] - Q) + 2.0*P1;
  P := SQRT (P2/6.0);
  IF NOT (P > 0.0) THEN
    BEGIN
      E[1] := Q; E[2] := Q; E[3] := Q;
      SYM3_EIGEN := E;
      EXIT;
    END;
  FOR I := 1 TO 3 DO
    FOR K := 1 TO 3 DO
      IF I = K THEN B.MAT[I,K] := (A.MAT[I,K] - Q)/P
      ELSE B.MAT[I,K] := A.MAT[I,K]/P;
  DET_B := B.MAT[1,1]*(B.MAT[2,2]*B.MAT[3,3] - B.MAT[2,3]*B.MAT[3,2])
           - B.MAT[1,2]*(B.MAT[2,1]*B.MAT[3,3] - B.MAT[2,3]*B.MAT[3,1])
           + B.MAT[1,3]*(B.MAT[2,1]*B.MAT[3,2] - B.MAT[2,2]*B.MAT[3,1]);
  R := 0.5*DET_B;                          (* CLAMP TO -1..1, NAN STAYS *)
  IF R < -1.0 THEN R := -1.0;
  IF R > 1.0 THEN R := 1.0;
  PHI := ACOS_R (R)/3.0;
  HI := Q + 2.0*P*COS_R (PHI);
  LO := Q + 2.0*P*COS_R (PHI + TAU_D/3.0);
  E[1] := LO;
  E[2] := 3.0*Q - HI - LO;
  E[3] := HI;
  SYM3_EIGEN := E;
END;

(* ABS(DET J) / FROBENIUS NORM OF ADJ J                                      *)
FUNCTION SIGMA_MIN_ADJ (CONST J :TDREH_MATRIX) :REAL;
VAR COF :TDREH_MATRIX;
    DET, ADJ2 :REAL;
    I, K :INTEGER;

  FUNCTION C (R0, R1, C0, C1 :INTEGER) :REAL;
  BEGIN
    C := J.MAT[R0,C0]*J.MAT[R1,C1] - J.MAT[R0,C1]*J.MAT[R1,C0];
  END;

BEGIN
  COF.MAT[1,1] := C (2, 3, 2, 3);
  COF.MAT[1,2] := -C (2, 3, 1, 3);
  COF.MAT[1,3] := C (2, 3, 1, 2);
  COF.MAT[2,1] := -C (1, 3, 2, 3);
  COF.MAT[2,2] := C (1, 3, 1, 3);
  COF.MAT[2,3] := -C (1, 3, 1, 2);
  COF.MAT[3,1] := C (1, 2, 2, 3);
  COF.MAT[3,2] := -C (1, 2, 1, 3);
  COF.MAT[3,3] := C (1, 2, 1, 2);
  DET := J.MAT[1,1]*COF.MAT[1,1] + J.MAT[1,2]*COF.MAT[1,2] + J.MAT[1,3]*COF.MAT[1,3];
  ADJ2 := 0.0;
  FOR I := 1 TO 3 DO
    FOR K := 1 TO 3 DO
      ADJ2 := ADJ2 + COF.MAT[I,K]*COF.MAT[I,K];
  IF NOT (ADJ2 > 0.0) THEN
    BEGIN
      SIGMA_MIN_ADJ := 0.0;
      EXIT;
    END;
  SIGMA_MIN_ADJ := ABS (DET)/SQRT (ADJ2);
END;

(* The smallest singular value of J, from below: the smallest eigenvalue of *)
(* J'J less its rounding bound, and never below SIGMA_MIN_ADJ              *)
FUNCTION SIGMA_MIN_LOWER (CONST J :TDREH_MATRIX) :REAL;
VAR A :TDREH_MATRIX;
    FRO, LAM, BY_EIGEN :REAL;
    E :TDREI;
    I, K :INTEGER;
BEGIN
  A := MAT_TMUL (J, J);
  FRO := 0.0;
  FOR I := 1 TO 3 DO
    FOR K := 1 TO 3 DO
      FRO := FRO + A.MAT[I,K]*A.MAT[I,K];
  FRO := SQRT (FRO);
  E := SYM3_EIGEN (A);
  LAM := E[1] - 64.0*EPSILON_D*FRO;
  IF LAM > 0.0 THEN BY_EIGEN := SQRT (LAM) ELSE BY_EIGEN := 0.0;
  SIGMA_MIN_LOWER := FMAX_R (BY_EIGEN, SIGMA_MIN_ADJ (J));
END;

(* A bound M on the second derivative of the residual (MM/RAD^2) over the   *)
(* ball of radius R around the arm angles Q with wrist angle T5; FALSE when *)
(* the ball reaches G5 = 0 or +-180 degrees (docs/kinematics.md)            *)
FUNCTION HESSIAN_BOUND (CONSTREF G :TTRAFO_GLOBAL; CONST Q :TPOS_VEKTOR;
                        T5, R :REAL; VAR M :REAL) :BOOLEAN;
VAR A5, DT5, LO, HI, S, C, TAU, Q1, A2, M_U, RHO, NORM :REAL;
    E :TDREI;
    SC :TSC123;
    FORM :TDREH_MATRIX;
BEGIN
  HESSIAN_BOUND := FALSE;
  A5 := ABS (NORMALISE (T5));
  DT5 := A_Z3*R;
  LO := A5 - DT5;
  HI := A5 + DT5;
  IF NOT ((LO > 0.0) AND (HI < PI_D)) THEN EXIT;
  (* SIN IS CONCAVE AND ABS(COS) CONVEX ON (0, PI): EXTREMES AT THE ENDS *)
  S := FMIN_R (SIN_R (LO), SIN_R (HI));
  C := FMAX_R (ABS (COS_R (LO)), ABS (COS_R (HI)));
  TAU := TAN_R (0.5*HI);
  Q1 := SQRT (1.0 + TAU*TAU);
  A2 := A_Z3*A_Z3;
  WITH G, ARM DO
  BEGIN
    M_U := L6*(Q1*(A2*C/S + B_Z3 + TAU*A2) + (1.0 + TAU*TAU)*A2 + TAU*B_Z3);
    (* W(Q) = RHO*E_R + Z*E_Z: A QUADRATIC FORM BOUNDED BY ITS MATRIX'S     *)
    (* LARGEST EIGENVALUE                                                   *)
    SC := SC123 (Q.VEC[1], Q.VEC[2], Q.VEC[3]);
    RHO := ABS (L3 - L2*SC.S2 - L4*SC.S23 + L5*SC.C23) + (L2 + SQRT_2_D*L56)*R;
    FORM.MAT[1,1] := RHO;     FORM.MAT[1,2] := L2 + L56; FORM.MAT[1,3] := L56;
    FORM.MAT[2,1] := L2 + L56; FORM.MAT[2,2] := L2 + L56; FORM.MAT[2,3] := L56;
    FORM.MAT[3,1] := L56;     FORM.MAT[3,2] := L56;      FORM.MAT[3,3] := L56;
    NORM := 2.0*(RHO + 3.0*L2 + 5.0*L56);
  END;
  E := SYM3_EIGEN (FORM);
  M := (E[3] + 64.0*EPSILON_D*NORM) + M_U;
  HESSIAN_BOUND := TRUE;
END;

(* ik/newton.rs jacobian_at: the difference Jacobian at the arm angles Q    *)
FUNCTION JACOBI_BEI (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                     CONST Q :TPOS_VEKTOR) :TDREH_MATRIX;
VAR SC :TSC123;
    E :TAUSW;
    FC :TPOS_VEKTOR;
    J :TDREH_MATRIX;
    R, C :INTEGER;
BEGIN
  SC := SC123 (Q.VEC[1], Q.VEC[2], Q.VEC[3]);
  E := AUSWERTUNG (G, P, SC);
  FOR C := 1 TO 3 DO
  BEGIN
    FC := AUSW_GEDREHT (G, P, E, SC, C);
    FOR R := 1 TO 3 DO
      J.MAT[R,C] := (FC.VEC[R] - E.F.VEC[R])/FD_STEP_RAD;
  END;
  JACOBI_BEI := J;
END;

(* certify.rs unique_in_box: SOL (from IK_LOESEN for ZIEL and ALT) is the   *)
(* only solution in the box of half-widths H (DH, RAD), by the              *)
(* Newton-Kantorovich bound                                                 *)
FUNCTION UNIQUE_IN_BOX (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                        CONST ALT :TGELENK; CONST SOL :TIK_LOESUNG;
                        CONST H :TGELENK) :BOOLEAN;
VAR T5, A5, R, VZ, DIST, REACH, M, FD_ERR, SIGMA, RADIUS :REAL;
    Q :TPOS_VEKTOR;
    JAC :TDREH_MATRIX;
BEGIN
  UNIQUE_IN_BOX := FALSE;
  T5 := NORMALISE (SOL.GEL[5]);
  A5 := ABS (T5);
  IF NOT (FMIN_R (A5, PI_D - A5) > H[5]) THEN EXIT;
  R := SQRT (H[1]*H[1] + H[2]*H[2] + H[3]*H[3]);
  Q := VEC3 (SOL.GEL[1], SOL.GEL[2], SOL.GEL[3]);
  (* THE BALL MUST REACH PAST THE BOX BY THE JACOBIAN'S DISTANCE TOO *)
  IF T5 >= 0.0 THEN VZ := 1.0 ELSE VZ := -1.0;
  IF FINITE_R (SOL.JAC_DIST) AND (SOL.JAC_VZ = VZ)
  THEN
    BEGIN
      JAC := SOL.JAC;
      DIST := SOL.JAC_DIST;
    END
  ELSE
    BEGIN
      JAC := JACOBI_BEI (G, IK_PROBLEM (ZIEL, ALT, TRUE, VZ), Q);
      DIST := 0.0;
    END;
  REACH := FMAX_R (R, DIST + FD_STEP_RAD);
  IF NOT HESSIAN_BOUND (G, Q, T5, REACH, M) THEN EXIT;
  (* ABS(J(QSTAR) - J_FD) <= M*(DIST + H_FD/2) + 2*NOISE/H_FD PER COLUMN *)
  FD_ERR := A_Z3*(M*(DIST + 0.5*FD_STEP_RAD) + 2.0*FD_NOISE_MM/FD_STEP_RAD);
  SIGMA := SIGMA_MIN_LOWER (JAC) - FD_ERR;
  IF NOT (SIGMA > 0.0) THEN EXIT;
  RADIUS := RADIUS_SAFETY*(2.0*SIGMA/M) - 2.0*SOL.FEHLER/SIGMA;
  UNIQUE_IN_BOX := R < RADIUS;
END;

(* certify.rs local_root_unique: H has exactly one certified simple root at *)
(* G5* within H5 of it, and every other certified root in that window gives *)
(* arm angles outside the box on all four branches                          *)
FUNCTION LOCAL_ROOT_UNIQUE (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL;
                            CONST Q :TPOS_VEKTOR; T5 :REAL; CONST H :TGELENK) :BOOLEAN;
VAR H5, W, TAU, C, SC, CC, U, N, LAM, MU, WGT, BOUND, BLO, BHI, PM :REAL;
    V, ERR, B :TBERN;
    P :TSTUECKE;
    BS :TZWEIGE;
    QA :TPOS_VEKTOR;
    J, K, T, I, OURS :INTEGER;
    INSIDE :BOOLEAN;
BEGIN
  LOCAL_ROOT_UNIQUE := FALSE;
  H5 := H[5];
  W := LOCAL_SPAN*H5;
  IF NOT ((W > 0.0) AND (W < 0.5*PI_D)) THEN EXIT;
  TAU := TAN_R (0.5*W);
  (* CENTRE C WITH TAN((T5 - C)/2) = -TAU/3: G5* AT S = -1/3 *)
  C := T5 + 2.0*ATAN_R (TAU/3.0);
  SC := SIN_R (0.5*C);
  CC := COS_R (0.5*C);
  FOR J := 0 TO BERN_GRAD DO
  BEGIN
    U := TAU*NODES_BITS.D[J];
    N := SQRT (1.0 + U*U);
    LAM := (CC - SC*U)/N;
    MU := (SC + CC*U)/N;
    H_WERT (G, TG, LAM, MU, V[J], ERR[J]);
    WGT := POW12 (N);
    V[J] := V[J]*WGT;
    ERR[J] := ERR[J]*WGT;
  END;
  BERN_FROM_VALUES (V, ERR, B, BOUND);
  BERN_ISOLATE (B, BOUND, P);
  (* THE BOX IN CHART COORDINATES; ONLY PIECES MEETING IT MATTER *)
  BLO := TAN_R (0.5*((T5 - H5) - C))/TAU;
  BHI := TAN_R (0.5*((T5 + H5) - C))/TAU;
  OURS := 0;
  FOR I := 1 TO P.LEN DO
    WITH P.LISTE[I] DO
    BEGIN
      IF (HI < BLO) OR (LO > BHI) THEN CONTINUE;
      IF ART <> ART_EINE THEN EXIT;
      IF (LO <= STERN) AND (STERN <= HI) THEN
        BEGIN
          INC (OURS);
          CONTINUE;
        END;
      (* ANOTHER ROOT IN THE WINDOW: ITS SOLUTION IS ONE OF THE FOUR BRANCHES *)
      U := TAU*WURZEL;
      N := SQRT (1.0 + U*U);
      LAM := (CC - SC*U)/N;
      MU := (SC + CC*U)/N;
      IF NOT ZWEIGE (G, TG, LAM, MU, BS) THEN EXIT;
      FOR K := 1 TO 2 DO
      BEGIN
        PM := 1.0;
        FOR T := 1 TO 2 DO
        BEGIN
          QA := ARM_WINKEL (BS[K], LAM, PM);
          INSIDE := (ANG_DIST (QA.VEC[1], Q.VEC[1]) <= H[1] + OTHER_ROOT_SLACK_RAD)
                    AND (ANG_DIST (QA.VEC[2], Q.VEC[2]) <= H[2] + OTHER_ROOT_SLACK_RAD)
                    AND (ANG_DIST (QA.VEC[3], Q.VEC[3]) <= H[3] + OTHER_ROOT_SLACK_RAD);
          IF INSIDE THEN EXIT;
          PM := -1.0;
        END;
      END;
    END;
  LOCAL_ROOT_UNIQUE := (NOT P.UEBERLAUF) AND (OURS = 1);
END;

FUNCTION PROVE_UNIQUE (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                       CONST ALT :TGELENK; CONST SOL :TIK_LOESUNG;
                       CONST H :TGELENK) :TBEWEIS;
BEGIN
  IF UNIQUE_IN_BOX (G, ZIEL, ALT, SOL, H) THEN PROVE_UNIQUE := BEWEIS_KANTOROVICH
  ELSE IF LOCAL_ROOT_UNIQUE (G, ZIEL_AUS (G, ZIEL), VEC3 (SOL.GEL[1], SOL.GEL[2], SOL.GEL[3]),
                             NORMALISE (SOL.GEL[5]), H)
  THEN PROVE_UNIQUE := BEWEIS_LOKAL
  ELSE PROVE_UNIQUE := BEWEIS_KEIN;
END;

(*--------------------------------------------------------------------------*)
(* trafo.rs: the nearest solution                                           *)
(*--------------------------------------------------------------------------*)

FUNCTION ACHS_ABSTAND (CONST MK, MK_ALT :TGELENK) :TABSTAND;
VAR D, LINF, TWO :REAL;
    I :INTEGER;
    A :TABSTAND;
BEGIN
  LINF := 0.0;
  TWO := 0.0;
  FOR I := 1 TO 6 DO
  BEGIN
    D := ABS (MK[I] - MK_ALT[I]);
    LINF := FMAX_R (LINF, D);
    TWO := TWO + D*D;
  END;
  A.LINF := LINF;
  A.L2 := SQRT (TWO);
  ACHS_ABSTAND := A;
END;

FUNCTION NAEHER (CONST A, B :TABSTAND) :BOOLEAN;
BEGIN
  IF ABS (A.LINF - B.LINF) <= NEAREST_TIE_RAD
  THEN NAEHER := A.L2 < B.L2
  ELSE NAEHER := A.LINF < B.LINF;
END;

(* The saturating sum of the iteration counter (i16::saturating_add)        *)
FUNCTION ITER_PLUS (ITER :INTEGER; SPENT :LONGINT) :INTEGER;
BEGIN
  IF SPENT > 32767 THEN SPENT := 32767;
  IF ITER + SPENT > 32767 THEN ITER_PLUS := 32767 ELSE ITER_PLUS := ITER + SPENT;
END;

FUNCTION NAECHSTE_LOESUNG_PFAD (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                                CONST G_ALT, MK_ALT :TGELENK; VAR MK :TGELENK;
                                VAR ITER :INTEGER; VAR PFAD :TPFAD) :INTEGER;
VAR SOL :TIK_LOESUNG;
    RC_FAST, RC_ALL, K, I :INTEGER;
    AUS, W, H, BEST :TGELENK;
    D, BD :TABSTAND;
    L :TLOESUNGEN;
    HAVE :BOOLEAN;
BEGIN
  RC_FAST := IK_LOESEN (G, ZIEL, G_ALT, SOL);
  ITER := 0;
  IF RC_FAST = TE_OK THEN
    BEGIN
      ITER := SOL.ITER;
      AUS := ZU_MASCHINE (G, SOL.GEL, G_ALT, MK_ALT);
      D := ACHS_ABSTAND (AUS, MK_ALT);
      (* ANY SOLUTION AT MOST AS NEAR LIES WITHIN D OF THE OLD AXES ON EVERY *)
      (* MACHINE AXIS, SO WITHIN D + ABS(AUS_I - OLD_I) OF THIS ONE ON AXIS  *)
      (* I; THE COUPLING MAPS THAT TO THESE DH HALF-WIDTHS                   *)
      FOR I := 1 TO 6 DO
        W[I] := D.LINF + ABS (AUS[I] - MK_ALT[I]);
      WITH G.KOPPL DO
      BEGIN
        H[1] := W[1];
        H[2] := W[2];
        H[3] := W[3] + ABS (F4)*W[2];
        H[4] := W[4];
        H[5] := W[5] + ABS (F1)*W[4];
        H[6] := W[6] + ABS (F2)*W[4] + ABS (F3)*W[5];
      END;
      CASE PROVE_UNIQUE (G, ZIEL, G_ALT, SOL, H) OF
        BEWEIS_KANTOROVICH :
          BEGIN
            MK := AUS;
            PFAD := PFAD_SCHNELL;
            NAECHSTE_LOESUNG_PFAD := TE_OK;
            EXIT;
          END;
        BEWEIS_LOKAL :
          BEGIN
            MK := AUS;
            PFAD := PFAD_LOKAL;
            NAECHSTE_LOESUNG_PFAD := TE_OK;
            EXIT;
          END;
        BEWEIS_KEIN : ;
      END;
    END;
  PFAD := PFAD_ALLE;
  RC_ALL := ALLE_LOESUNGEN (G, ZIEL, G_ALT, G.PM_1, L);
  IF RC_ALL <> TE_OK THEN
    BEGIN
      IF RC_ALL = TE_GELENK_2 THEN NAECHSTE_LOESUNG_PFAD := TE_GELENK_2
      ELSE IF RC_FAST = TE_OK THEN
        BEGIN
          (* A SAFEGUARD THAT NO TEST HAS REACHED: THE FAST PATH'S SOLUTION *)
          (* IS A TRUE ONE                                                  *)
          MK := ZU_MASCHINE (G, SOL.GEL, G_ALT, MK_ALT);
          NAECHSTE_LOESUNG_PFAD := TE_OK;
        END
      ELSE NAECHSTE_LOESUNG_PFAD := RC_ALL;
      EXIT;
    END;
  HAVE := FALSE;
  BD.LINF := INFINITY;
  BD.L2 := INFINITY;
  FOR K := 1 TO L.LEN DO
  BEGIN
    AUS := ZU_MASCHINE (G, L.LISTE[K].THETA, G_ALT, MK_ALT);
    D := ACHS_ABSTAND (AUS, MK_ALT);
    IF (NOT HAVE) OR NAEHER (D, BD) THEN
      BEGIN
        BEST := AUS;
        BD := D;
        HAVE := TRUE;
      END;
  END;
  IF NOT HAVE THEN
    BEGIN
      NAECHSTE_LOESUNG_PFAD := TE_KEINE_KONV;
      EXIT;
    END;
  MK := BEST;
  ITER := ITER_PLUS (ITER, L.EVALUATIONS);
  NAECHSTE_LOESUNG_PFAD := TE_OK;
END;

FUNCTION NAECHSTE_LOESUNG (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                           CONST G_ALT, MK_ALT :TGELENK; VAR MK :TGELENK;
                           VAR ITER :INTEGER) :INTEGER;
VAR PFAD :TPFAD;
BEGIN
  NAECHSTE_LOESUNG := NAECHSTE_LOESUNG_PFAD (G, ZIEL, G_ALT, MK_ALT, MK, ITER, PFAD);
END;

(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
FUNCTION RTRANP35_ALL (CONST RK, MK_ALT :REALFELD; VAR AUS :TALLE_MK;
                       VAR KFG :TALLE_KFG; KIN :BYTE) :INTEGER;
(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
(* The prelude is RTRANP35's (trafo.rs Reverse::new): KIN, RTYP, finite     *)
(* inputs, the input domain (code 14), the old joints through the zero      *)
(* offsets and the coupling,                                                *)
(* the flange frame. Every solution must stay in the domain (code 14 for    *)
(* the call otherwise, trafo.rs Reverse::write).                           *)
LABEL 99;
VAR I, J, K, N, CODE :INTEGER;
    PM :REAL;
    MK_A, MZ, G_ALT :TGELENK;
    R1, R2 :THOMO_TRAMA;
    L :TLOESUNGEN;
    SOL :ARRAY [1..MAX_LOESUNGEN] OF TGELENK;
    CFG :ARRAY [1..MAX_LOESUNGEN] OF INTEGER;
    DIST :ARRAY [1..MAX_LOESUNGEN] OF TABSTAND;
    TS :TGELENK;
    ERG :REALFELD;
    TC :INTEGER;
    TD :TABSTAND;
BEGIN
  IF (KIN < 1) OR (KIN > MAX_KIN)
  THEN
    BEGIN
      TRANS_ERR := TE_KIN;
      RTRANP35_ALL := -TE_KIN;
      EXIT;
    END;
  WITH TRAFO_GLOBAL[KIN] DO
  BEGIN
    IF RTYP <> RTYP_T35 THEN
      BEGIN
        CODE := TE_NICHT_INIT;
        GOTO 99;
      END;
    N := AXANZ;
    IF N < AXANZ_MIN THEN N := AXANZ_MIN;
    IF N > MAX_ACHS THEN N := MAX_ACHS;
    CODE := TE_NICHT_ENDLICH;
    FOR I := 1 TO N DO
      IF NOT FINITE_R (RK[I]) THEN GOTO 99;
    FOR I := 1 TO 6 DO
      IF NOT FINITE_R (MK_ALT[I]) THEN GOTO 99;
    CODE := TE_DOMAENE;
    IF NOT DOMAENE_RTRAN (TRAFO_GLOBAL[KIN], RK, MK_ALT) THEN GOTO 99;
    (* THE OLD MK (RAD), AND WITH THE ZERO OFFSETS THROUGH THE COUPLING *)
    FOR I := 1 TO 6 DO
    BEGIN
      MK_A[I] := MK_ALT[I] * DEG_TO_RAD;
      MZ[I] := MK_A[I] + ZERO_OFS[I];
    END;
    PM := PM_1;
    G_ALT[1] := PM * MZ[1];
    G_ALT[2] := PM * MZ[2];
    G_ALT[3] := PM * (MZ[3] + KOPPL.F4*MZ[2]);
    G_ALT[4] := PM * MZ[4];
    G_ALT[5] := PM * (MZ[5] + KOPPL.F1*MZ[4]);
    G_ALT[6] := PM * (MZ[6] + KOPPL.F2*MZ[4] + KOPPL.F3*MZ[5]);
    R1.ORI := ROT_OAT (RK[4] * DEG_TO_RAD, RK[5] * DEG_TO_RAD, RK[6] * DEG_TO_RAD);
    R1.POS := VEC3 (RK[1], RK[2], RK[3]);
    R2 := FRAME_MUL (FRAME_MUL (I_RKSYS, R1), IG_MATRIX);

    CODE := ALLE_LOESUNGEN (TRAFO_GLOBAL[KIN], R2, G_ALT, PM, L);
    IF CODE <> TE_OK THEN GOTO 99;
    FOR K := 1 TO L.LEN DO
    BEGIN
      SOL[K] := ZU_MASCHINE (TRAFO_GLOBAL[KIN], L.LISTE[K].THETA, G_ALT, MK_A);
      CFG[K] := KONFIG_BYTE (L.LISTE[K].KONFIG);
      DIST[K] := ACHS_ABSTAND (SOL[K], MK_A);
    END;
    (* INSERTION SORT BY THE RTRAN METRIC (AT MOST 16) *)
    FOR K := 2 TO L.LEN DO
    BEGIN
      J := K;
      WHILE (J > 1) AND NAEHER (DIST[J], DIST[J - 1]) DO
      BEGIN
        TS := SOL[J]; SOL[J] := SOL[J - 1]; SOL[J - 1] := TS;
        TC := CFG[J]; CFG[J] := CFG[J - 1]; CFG[J - 1] := TC;
        TD := DIST[J]; DIST[J] := DIST[J - 1]; DIST[J - 1] := TD;
        DEC (J);
      END;
    END;
    FOR K := 1 TO L.LEN DO
    BEGIN
      ERG := MK_ALT;
      FOR I := 1 TO 6 DO
        ERG[I] := SOL[K][I] * RAD_TO_DEG;
      CODE := TE_DOMAENE;
      IF NOT ACHSEN_IM_BEREICH (TRAFO_GLOBAL[KIN], ERG) THEN GOTO 99;
    END;
    FOR K := 1 TO L.LEN DO
    BEGIN
      AUS[K] := MK_ALT;
      FOR I := 1 TO 6 DO
        AUS[K][I] := SOL[K][I] * RAD_TO_DEG;
      FOR I := 7 TO N DO
        AUS[K][I] := RK[I];
      KFG[K] := CFG[K];
    END;
    CODE := TE_OK;

99:
    TRANS_ERR := CODE;
    T35.TRANS_ERR := CODE;
  END;
  IF CODE = TE_OK THEN RTRANP35_ALL := L.LEN ELSE RTRANP35_ALL := -CODE;
END;

INITIALIZATION
  KONSTANTE_PRUEFEN ('NEAREST_TIE_RAD', NEAREST_TIE_RAD, $3DB330AA445BE654);
  KONSTANTE_PRUEFEN ('A_Z3', A_Z3, $3FFBB67AE8584CAA);
  KONSTANTE_PRUEFEN ('B_Z3', B_Z3, $4014000000000000);
  KONSTANTE_PRUEFEN ('FD_NOISE_MM', FD_NOISE_MM, $3DDB7CDFD9D7BDBB);
  KONSTANTE_PRUEFEN ('RADIUS_SAFETY', RADIUS_SAFETY, $3FECCCCCCCCCCCCD);
  KONSTANTE_PRUEFEN ('LOCAL_SPAN', LOCAL_SPAN, $3FF999999999999A);
  KONSTANTE_PRUEFEN ('OTHER_ROOT_SLACK_RAD', OTHER_ROOT_SLACK_RAD, $3EB0C6F7A0B5ED8D);
  KONSTANTE_PRUEFEN ('SQRT_2_D', SQRT_2_D, $3FF6A09E667F3BCD);
  KONSTANTE_PRUEFEN ('STERN', STERN, $BFD5555555555555);
END.
