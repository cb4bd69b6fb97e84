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
  FD_NOISE_MM   :REAL = 1.0E-10;   (* ROUNDING NOISE OF ONE RESIDUAL (MM)      *)
  JAC_ROUNDING  :REAL = 1.0E-13;   (* RELATIVE ROUNDING OF AN ANALYTIC ENTRY   *)
  (* THE WEIGHTS OF AXIS 1 TRIED BY UNIQUE_IN_BOX, FIRST THE PLAIN NORM     *)
  CERT_WEIGHTS  :ARRAY [1..3] OF REAL = (1.0, 0.3, 0.1);
  RADIUS_SAFETY :REAL = 0.9;       (* SAFETY FACTOR ON THE KANTOROVICH RADIUS  *)
  LOCAL_SPAN    :REAL = 1.6;       (* THE LOCAL CHART SPANS THIS MULTIPLE OF H5 *)
  OTHER_ROOT_SLACK_RAD :REAL = 1.0E-6;   (* SLACK ON ANOTHER ROOT'S ARM ANGLES *)
  SQRT_2_D      :REAL = 1.4142135623730951;
  STERN         :REAL = -0.3333333333333333;  (* -1/3: WHERE G5* SITS          *)
{$WRITEABLECONST ON}

(*--------------------------------------------------------------------------*)
(* certify.rs                                                               *)
(*--------------------------------------------------------------------------*)

(* certify.rs hessian_bound: a bound M on the second derivative of the      *)
(* residual (MM/RAD^2) in the norm ABS(D*DQ), D = DIAG(W, 1, 1), over the   *)
(* ball of radius R in that norm around arm angles whose wrist point lies  *)
(* RHO (MM) from axis 1 and whose wrist has SIN G5 = S5, COS G5 = C5; FALSE *)
(* when the ball reaches G5 = 0 or +-180 degrees (or is too wide for the   *)
(* small-angle formulas). No trigonometry: the range of G5 follows by      *)
(* angle addition (docs/kinematics.md).                                    *)
FUNCTION HESSIAN_BOUND (CONSTREF G :TTRAFO_GLOBAL; RHO, S5, C5, R, W :REAL;
                        VAR M :REAL) :BOOLEAN;
VAR A2, A, B, DT5, SD, CD, SA, S_LO, S_HI, C_LO, C_HI, S, C, TAU, Q1, M_U,
    M_W :REAL;
    FORM :TDREH_MATRIX;
    X, MX :TPOS_VEKTOR;
    I :INTEGER;
BEGIN
  HESSIAN_BOUND := FALSE;
  (* ABS(DZ3) <= ABS(D1) + ABS(D2+D3) <= A*ABS(D*DQ), ABS(DDZ3) <=          *)
  (* (5/4)*(ABS(D1) + ABS(D2+D3))^2 <= B*ABS(D*DQ)^2                        *)
  A2 := 1.0/(W*W) + 2.0;
  A := SQRT (A2);
  B := 1.25*A2;
  DT5 := A*R;
  IF NOT (DT5 <= SMALL_ANGLE_MAX_RAD) THEN EXIT;
  SMALL_SINCOS (DT5, SD, CD);
  SA := ABS (S5);
  (* G5 RANGES OVER ABS(G5 OF SOL) +- DT5 WITHIN (0, PI): SIN IS CONCAVE AND *)
  (* ABS(COS) HAS ITS MAXIMUM AT AN END THERE, TAN(G5/2) GROWS              *)
  S_LO := SA*CD - C5*SD;
  S_HI := SA*CD + C5*SD;
  IF NOT ((S_LO > 0.0) AND (S_HI > 0.0)) THEN EXIT;
  C_LO := C5*CD + SA*SD;
  C_HI := C5*CD - SA*SD;
  S := FMIN_R (S_LO, S_HI);
  C := FMAX_R (ABS (C_LO), ABS (C_HI));
  TAU := S_HI/(1.0 + C_HI);
  Q1 := SQRT (1.0 + TAU*TAU);
  WITH G, ARM DO
  BEGIN
    M_U := L6*(Q1*(A2*C/S + B + TAU*A2) + (1.0 + TAU*TAU)*A2 + TAU*B);
    (* W(Q) = RHO*E_R + Z*E_Z: A QUADRATIC FORM WITH A NONNEGATIVE MATRIX;  *)
    (* ITS LARGEST EIGENVALUE IS AT MOST MAX (MX)_I/X_I FOR ANY POSITIVE X  *)
    (* (COLLATZ-WIELANDT); TWO POWER STEPS MAKE X CLOSE                     *)
    RHO := RHO + (L2 + SQRT_2_D*L56)*R;
    FORM.MAT[1,1] := RHO/(W*W);  FORM.MAT[1,2] := (L2 + L56)/W; FORM.MAT[1,3] := L56/W;
    FORM.MAT[2,1] := (L2 + L56)/W; FORM.MAT[2,2] := L2 + L56;   FORM.MAT[2,3] := L56;
    FORM.MAT[3,1] := L56/W;      FORM.MAT[3,2] := L56;          FORM.MAT[3,3] := L56;
  END;
  X := VEC3 (1.0, 1.0, 0.5);
  FOR I := 1 TO 2 DO
    X := MAT_VEC (FORM, X);
  MX := MAT_VEC (FORM, X);
  M_W := FMAX_R (FMAX_R (MX.VEC[1]/X.VEC[1], MX.VEC[2]/X.VEC[2]), MX.VEC[3]/X.VEC[3])
         * (1.0 + 64.0*EPSILON_D);
  M := M_W + M_U;
  HESSIAN_BOUND := TRUE;
END;

(* certify.rs lambda_min_exceeds: the smallest eigenvalue of the symmetric  *)
(* 3x3 A exceeds MU: the LDL' pivots of A - MU*I are positive, each by more *)
(* than its rounding                                                        *)
FUNCTION LAMBDA_MIN_UEBER (CONST A :TDREH_MATRIX; MU :REAL) :BOOLEAN;
VAR MARGIN, D1, D2, D3, L21, L31, L32 :REAL;
BEGIN
  LAMBDA_MIN_UEBER := FALSE;
  MARGIN := 64.0*EPSILON_D*(A.MAT[1,1] + A.MAT[2,2] + A.MAT[3,3]);
  D1 := A.MAT[1,1] - MU;
  IF NOT (D1 > MARGIN) THEN EXIT;
  L21 := A.MAT[2,1]/D1;
  L31 := A.MAT[3,1]/D1;
  D2 := (A.MAT[2,2] - MU) - L21*L21*D1;
  IF NOT (D2 > MARGIN) THEN EXIT;
  L32 := (A.MAT[3,2] - L31*L21*D1)/D2;
  D3 := (A.MAT[3,3] - MU) - L31*L31*D1 - L32*L32*D2;
  LAMBDA_MIN_UEBER := D3 > MARGIN;
END;

(* certify.rs unique_in_box: SOL (from IK_LOESEN for ZIEL and ALT) is the   *)
(* only solution in the box of half-widths H (DH, RAD), by the              *)
(* Newton-Kantorovich bound in one of the norms of CERT_WEIGHTS             *)
FUNCTION UNIQUE_IN_BOX (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                        CONST ALT :TGELENK; CONST SOL :TIK_LOESUNG;
                        CONST H :TGELENK) :BOOLEAN;
VAR T5, A5, VZ, DIST, JMAX, W, R, REACH, M, PER_COL, FD_ERR, K, NEED, MU :REAL;
    Q :TPOS_VEKTOR;
    JAC, JS :TDREH_MATRIX;
    ANALYTISCH :BOOLEAN;
    I, C, NW :INTEGER;
BEGIN
  UNIQUE_IN_BOX := FALSE;
  T5 := NORMALISE (SOL.GEL[5]);
  A5 := ABS (T5);
  IF NOT (FMIN_R (A5, PI_D - A5) > H[5]) THEN EXIT;
  Q := VEC3 (SOL.GEL[1], SOL.GEL[2], SOL.GEL[3]);
  (* THE BALL MUST REACH PAST THE BOX BY THE JACOBIAN'S DISTANCE TOO *)
  IF T5 >= 0.0 THEN VZ := 1.0 ELSE VZ := -1.0;
  IF FINITE_R (SOL.JAC_DIST) AND (SOL.JAC_VZ = VZ)
  THEN
    BEGIN
      JAC := SOL.JAC;
      DIST := SOL.JAC_DIST;
      ANALYTISCH := SOL.JAC_ANALYTISCH;
    END
  ELSE
    BEGIN
      JAC := JACOBI_BEI (G, IK_PROBLEM (ZIEL, ALT, TRUE, VZ), Q, ANALYTISCH);
      DIST := 0.0;
    END;
  JMAX := 0.0;
  FOR I := 1 TO 3 DO
    FOR C := 1 TO 3 DO
      JMAX := FMAX_R (JMAX, ABS (JAC.MAT[I,C]));
  FOR NW := 1 TO 3 DO
  BEGIN
    W := CERT_WEIGHTS[NW];
    (* IN THE NORM ABS(D*DQ), D = DIAG(W, 1, 1): THE BOX'S RADIUS, J*D^-1 *)
    R := SQRT (W*W*H[1]*H[1] + H[2]*H[2] + H[3]*H[3]);
    REACH := FMAX_R (R, DIST + FD_STEP_RAD);
    IF NOT HESSIAN_BOUND (G, SOL.RHO, SOL.S5, SOL.C5, REACH, W, M) THEN CONTINUE;
    (* ABS(J(Q_SOL) - J) <= M*DIST, PLUS FOR A DIFFERENCE JACOBIAN         *)
    (* M*H_FD/2 + 2*NOISE/H_FD, PER COLUMN (DIVIDED BY W IN THE FIRST),     *)
    (* SQRT(3) COLUMNS; AN ANALYTIC ONE CARRIES ROUNDING ONLY               *)
    IF ANALYTISCH
    THEN PER_COL := M*DIST + JAC_ROUNDING*JMAX
    ELSE PER_COL := M*(DIST + 0.5*FD_STEP_RAD) + 2.0*FD_NOISE_MM/FD_STEP_RAD;
    FD_ERR := A_Z3*PER_COL/W;
    (* R < RADIUS_SAFETY*2*SIGMA/M - 2*ABS(F(Q_SOL))/SIGMA EXACTLY WHEN SIGMA  *)
    (* EXCEEDS THE POSITIVE ROOT OF 2*RADIUS_SAFETY*SIGMA^2 - R*M*SIGMA     *)
    (* - 2*ABS(F(Q_SOL))*M: SIGMA_MIN(J*D^-1)^2 IS TESTED AGAINST IT, WITHOUT  *)
    (* THE EIGENVALUES                                                      *)
    K := 2.0*RADIUS_SAFETY;
    NEED := (R*M + SQRT (R*R*M*M + 8.0*K*SOL.FEHLER*M))/(2.0*K);
    MU := (NEED + FD_ERR)*(NEED + FD_ERR);
    FOR I := 1 TO 3 DO
    BEGIN
      JS.MAT[I,1] := JAC.MAT[I,1]/W;
      JS.MAT[I,2] := JAC.MAT[I,2];
      JS.MAT[I,3] := JAC.MAT[I,3];
    END;
    IF LAMBDA_MIN_UEBER (MAT_TMUL (JS, JS), MU) THEN
      BEGIN
        UNIQUE_IN_BOX := TRUE;
        EXIT;
      END;
  END;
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

(*--------------------------------------------------------------------------*)
(* ik/minimax.rs: the nearest member of a continuum, exactly               *)
(*--------------------------------------------------------------------------*)

TYPE
  TRICHT = ARRAY [1..2] OF TGELENK;   (* the free directions A_J (RAD/RAD)   *)
  TPARAM = ARRAY [1..2] OF REAL;      (* the free parameters X               *)

(* minimax.rs nearer: smaller L-infinity, ties within TIE by L2             *)
FUNCTION NAEHER_TIE (CONST A, B :TABSTAND; TIE :REAL) :BOOLEAN;
BEGIN
  IF ABS (A.LINF - B.LINF) <= TIE
  THEN NAEHER_TIE := A.L2 < B.L2
  ELSE NAEHER_TIE := A.LINF < B.LINF;
END;

(* minimax.rs norms of changes: (L-INFINITY, L2) of B + SUM_J X_J*A_J       *)
FUNCTION AFFIN_ABSTAND (CONST B :TGELENK; CONST A :TRICHT; M :INTEGER;
                        CONST X :TPARAM) :TABSTAND;
VAR I, J :INTEGER;
    V, INF, TWO :REAL;
    D :TABSTAND;
BEGIN
  INF := 0.0;
  TWO := 0.0;
  FOR I := 1 TO 6 DO
  BEGIN
    V := B[I];
    FOR J := 1 TO M DO
      V := V + A[J][I]*X[J];
    INF := FMAX_R (INF, ABS (V));
    TWO := TWO + V*V;
  END;
  D.LINF := INF;
  D.L2 := SQRT (TWO);
  AFFIN_ABSTAND := D;
END;

(* minimax.rs nearest_affine: the parameters X of the member nearest by    *)
(* RTRAN's rule for axis changes B + SUM_J X_J*A_J (M = 1 or 2 free         *)
(* parameters; RAD) and its distance D; TIE is the L-infinity tie width     *)
PROCEDURE NAECHSTES_AFFIN (CONST B :TGELENK; CONST A :TRICHT; M :INTEGER; TIE :REAL;
                           VAR X :TPARAM; VAR D :TABSTAND);
VAR BEST, Y, PX :TPARAM;
    BD, PD :TABSTAND;
    I, J, P, Q, R, K :INTEGER;
    AI, SG, DEN, ZP, LO, HI, T1, T2, T, DET, NN, ND, REST, DGD, LIN, U :REAL;
    BP, AP0, AP1, BQ, AQ0, AQ1, BR, AR0, AR1, M00, M01, C0, M10, M11, C1 :REAL;
    G :ARRAY [1..2, 1..2] OF REAL;
    H, N, XP, DD, NQ, GD, GX :TPARAM;
    CC, CQ :REAL;
    EMPTY :BOOLEAN;

  PROCEDURE ERWAEGEN (CONST Z :TPARAM);   (* consider: strictly smaller L-inf *)
  VAR E :TABSTAND;
  BEGIN
    IF NOT (FINITE_R (Z[1]) AND FINITE_R (Z[2])) THEN EXIT;
    E := AFFIN_ABSTAND (B, A, M, Z);
    IF E.LINF < BD.LINF THEN
      BEGIN
        BEST := Z;
        BD := E;
      END;
  END;

  PROCEDURE ANBIETEN (CONST Z :TPARAM);   (* offer: a tie nearer by L2       *)
  VAR E :TABSTAND;
  BEGIN
    IF NOT (FINITE_R (Z[1]) AND FINITE_R (Z[2])) THEN EXIT;
    E := AFFIN_ABSTAND (B, A, M, Z);
    IF (E.LINF <= ZP) AND NAEHER_TIE (E, PD, TIE) THEN
      BEGIN
        PX := Z;
        PD := E;
      END;
  END;

  PROCEDURE STUECK (P :INTEGER; VAR BB, A0, A1 :REAL);   (* piece P (0..11) *)
  VAR S :REAL;
      II :INTEGER;
  BEGIN
    II := P DIV 2 + 1;
    IF P MOD 2 = 0 THEN S := 1.0 ELSE S := -1.0;
    BB := S*B[II];
    A0 := S*A[1][II];
    A1 := S*A[2][II];
  END;

  PROCEDURE BEDINGUNG (P :INTEGER; VAR NV :TPARAM; VAR CV :REAL);   (* cons *)
  VAR S :REAL;
      II :INTEGER;
  BEGIN
    II := P DIV 2 + 1;
    IF P MOD 2 = 0 THEN S := 1.0 ELSE S := -1.0;
    NV[1] := S*A[1][II];
    NV[2] := S*A[2][II];
    CV := ZP - S*B[II];
  END;

BEGIN
  IF M < 1 THEN M := 1;
  IF M > 2 THEN M := 2;
  BEST[1] := 0.0;
  BEST[2] := 0.0;
  BD := AFFIN_ABSTAND (B, A, M, BEST);
  IF M = 1 THEN
    BEGIN
      FOR I := 1 TO 6 DO
      BEGIN
        AI := A[1][I];
        IF AI <> 0.0 THEN
          BEGIN
            Y[1] := -B[I]/AI;
            Y[2] := 0.0;
            ERWAEGEN (Y);
          END;
        FOR J := I + 1 TO 6 DO
        BEGIN
          SG := 1.0;
          FOR K := 1 TO 2 DO
          BEGIN
            DEN := AI - SG*A[1][J];
            IF DEN <> 0.0 THEN
              BEGIN
                Y[1] := -(B[I] - SG*B[J])/DEN;
                Y[2] := 0.0;
                ERWAEGEN (Y);
              END;
            SG := -1.0;
          END;
        END;
      END;
    END
  ELSE
    FOR P := 0 TO 11 DO
    BEGIN
      STUECK (P, BP, AP0, AP1);
      FOR Q := P + 1 TO 11 DO
      BEGIN
        STUECK (Q, BQ, AQ0, AQ1);
        FOR R := Q + 1 TO 11 DO
        BEGIN
          STUECK (R, BR, AR0, AR1);
          M00 := AP0 - AQ0;
          M01 := AP1 - AQ1;
          C0 := BQ - BP;
          M10 := AP0 - AR0;
          M11 := AP1 - AR1;
          C1 := BR - BP;
          DET := M00*M11 - M01*M10;
          IF DET <> 0.0 THEN
            BEGIN
              Y[1] := (C0*M11 - M01*C1)/DET;
              Y[2] := (M00*C1 - C0*M10)/DET;
              ERWAEGEN (Y);
            END;
        END;
      END;
    END;
  ZP := BD.LINF + TIE;
  PX := BEST;
  PD := BD;
  (* LEAST SQUARES: G*X = -H WITH G = SUM A_I A_I', H = SUM B_I A_I *)
  FOR J := 1 TO 2 DO
  BEGIN
    H[J] := 0.0;
    FOR K := 1 TO 2 DO
      G[J, K] := 0.0;
  END;
  FOR I := 1 TO 6 DO
    FOR J := 1 TO M DO
    BEGIN
      H[J] := H[J] + B[I]*A[J][I];
      FOR K := 1 TO M DO
        G[J, K] := G[J, K] + A[J][I]*A[K][I];
    END;
  IF M = 1 THEN
    BEGIN
      IF G[1, 1] > 0.0 THEN
        BEGIN
          (* THE TIE INTERVAL OF T, THEN THE LEAST-SQUARES T CLAMPED INTO IT *)
          LO := NEGINFINITY;
          HI := INFINITY;
          FOR I := 1 TO 6 DO
          BEGIN
            AI := A[1][I];
            IF AI <> 0.0 THEN
              BEGIN
                T1 := (-ZP - B[I])/AI;
                T2 := (ZP - B[I])/AI;
                LO := FMAX_R (LO, FMIN_R (T1, T2));
                HI := FMIN_R (HI, FMAX_R (T1, T2));
              END;
          END;
          IF LO <= HI THEN
            BEGIN
              T := CLAMP_R (-H[1]/G[1, 1], LO, HI);
              Y[1] := T;
              Y[2] := 0.0;
              ANBIETEN (Y);
            END;
        END;
      X := PX;
      D := PD;
      EXIT;
    END;
  DET := G[1, 1]*G[2, 2] - G[1, 2]*G[2, 1];
  IF DET <> 0.0 THEN
    BEGIN
      Y[1] := (-H[1]*G[2, 2] + H[2]*G[1, 2])/DET;
      Y[2] := (-H[2]*G[1, 1] + H[1]*G[2, 1])/DET;
      ANBIETEN (Y);
    END;
  (* THE EDGES OF THE TIE POLYGON: N.X <= C FOR N = S*A_I, C = ZP - S*B_I *)
  FOR P := 0 TO 11 DO
  BEGIN
    BEDINGUNG (P, N, CC);
    NN := N[1]*N[1] + N[2]*N[2];
    IF NN = 0.0 THEN CONTINUE;
    XP[1] := N[1]*CC/NN;
    XP[2] := N[2]*CC/NN;
    DD[1] := -N[2];
    DD[2] := N[1];
    LO := NEGINFINITY;
    HI := INFINITY;
    EMPTY := FALSE;
    FOR Q := 0 TO 11 DO
    BEGIN
      IF Q = P THEN CONTINUE;
      BEDINGUNG (Q, NQ, CQ);
      ND := NQ[1]*DD[1] + NQ[2]*DD[2];
      REST := CQ - (NQ[1]*XP[1] + NQ[2]*XP[2]);
      IF ND > 0.0 THEN HI := FMIN_R (HI, REST/ND)
      ELSE IF ND < 0.0 THEN LO := FMAX_R (LO, REST/ND)
      ELSE IF REST < 0.0 THEN EMPTY := TRUE;
    END;
    IF EMPTY OR NOT (LO <= HI) THEN CONTINUE;
    GD[1] := G[1, 1]*DD[1] + G[1, 2]*DD[2];
    GD[2] := G[2, 1]*DD[1] + G[2, 2]*DD[2];
    DGD := DD[1]*GD[1] + DD[2]*GD[2];
    GX[1] := G[1, 1]*XP[1] + G[1, 2]*XP[2] + H[1];
    GX[2] := G[2, 1]*XP[1] + G[2, 2]*XP[2] + H[2];
    LIN := DD[1]*GX[1] + DD[2]*GX[2];
    IF DGD > 0.0 THEN U := -LIN/DGD ELSE U := 0.0;
    U := CLAMP_R (U, LO, HI);
    Y[1] := XP[1] + U*DD[1];
    Y[2] := XP[2] + U*DD[2];
    ANBIETEN (Y);
  END;
  X := PX;
  D := PD;
END;

(*--------------------------------------------------------------------------*)
(* trafo/continuum.rs: RTRAN's rule on a continuum                          *)
(*--------------------------------------------------------------------------*)

(* machine_dir: the machine-axis change (RAD) of a DH change D (RAD), the   *)
(* linear part of the decoupling                                            *)
FUNCTION MASCHINEN_RICHTUNG (CONSTREF G :TTRAFO_GLOBAL; CONST D :TGELENK) :TGELENK;
VAR PM, M2, M4, M5 :REAL;
    R :TGELENK;
BEGIN
  PM := G.PM_1;
  M2 := PM*D[2];
  M4 := PM*D[4];
  M5 := PM*D[5] - G.KOPPL.F1*M4;
  R[1] := PM*D[1];
  R[2] := M2;
  R[3] := PM*D[3] - G.KOPPL.F4*M2;
  R[4] := M4;
  R[5] := M5;
  R[6] := PM*D[6] - G.KOPPL.F2*M4 - G.KOPPL.F3*M5;
  MASCHINEN_RICHTUNG := R;
END;

(* nearest_member: the member (machine axes, RAD) nearest MK_ALT of the     *)
(* continuum through MK (one member, unwrapped) with the free bits FREI,    *)
(* over the 2*PI-shifts -1..1 of axes 5 and 6                               *)
FUNCTION NAECHSTES_MITGLIED (CONSTREF G :TTRAFO_GLOBAL; CONST MK, MK_ALT :TGELENK;
                             FREI :INTEGER; SIGMA :REAL) :TGELENK;
CONST SHIFTS = 1;
VAR A :TRICHT;
    E, B0, B, OUT, BEST :TGELENK;
    M, I, J, K5, K6 :INTEGER;
    X :TPARAM;
    D, BD :TABSTAND;
    HAVE :BOOLEAN;
    V :REAL;
BEGIN
  FOR J := 1 TO 2 DO
    FOR I := 1 TO 6 DO
      A[J][I] := 0.0;
  M := 0;
  IF (FREI AND CONT_AXIS1) <> 0 THEN
    BEGIN
      E[1] := 1.0; E[2] := 0.0; E[3] := 0.0; E[4] := 0.0; E[5] := 0.0; E[6] := -SIGMA;
      INC (M);
      A[M] := MASCHINEN_RICHTUNG (G, E);
    END;
  IF (FREI AND CONT_WRIST) <> 0 THEN
    BEGIN
      E[1] := 0.0; E[2] := 0.0; E[3] := 0.0; E[4] := 1.0; E[5] := 0.0; E[6] := -1.0;
      INC (M);
      A[M] := MASCHINEN_RICHTUNG (G, E);
    END;
  IF M = 0 THEN
    BEGIN
      NAECHSTES_MITGLIED := MK;
      EXIT;
    END;
  FOR I := 1 TO 6 DO
    B0[I] := MK[I] - MK_ALT[I];
  HAVE := FALSE;
  BD.LINF := INFINITY;
  BD.L2 := INFINITY;
  BEST := MK;
  FOR K5 := -SHIFTS TO SHIFTS DO
    FOR K6 := -SHIFTS TO SHIFTS DO
    BEGIN
      B := B0;
      B[5] := B[5] + 2.0*PI_D*K5;
      B[6] := B[6] + 2.0*PI_D*K6;
      NAECHSTES_AFFIN (B, A, M, NEAREST_TIE_RAD, X, D);
      IF (NOT HAVE) OR NAEHER (D, BD) THEN
        BEGIN
          FOR I := 1 TO 6 DO
          BEGIN
            V := B[I];
            FOR J := 1 TO M DO
              V := V + A[J][I]*X[J];
            OUT[I] := MK_ALT[I] + V;
          END;
          BEST := OUT;
          BD := D;
          HAVE := TRUE;
        END;
    END;
  NAECHSTES_MITGLIED := BEST;
END;

(* rtran.rs member: the machine axes (RAD) of solution S unwrapped to the   *)
(* old values; for a member of a continuum the nearest member               *)
FUNCTION MITGLIED (CONSTREF G :TTRAFO_GLOBAL; CONST S :TLOESUNG;
                   CONST G_ALT, MK_ALT :TGELENK; SIGMA :REAL) :TGELENK;
VAR AUS :TGELENK;
BEGIN
  AUS := ZU_MASCHINE (G, S.THETA, G_ALT, MK_ALT);
  IF S.FREI = 0 THEN MITGLIED := AUS
  ELSE MITGLIED := NAECHSTES_MITGLIED (G, AUS, MK_ALT, S.FREI, SIGMA);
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
    SIGMA :REAL;
BEGIN
  (* ON THE AXIS-1 SET, AND FOR A FAST-PATH ANSWER WITH G5 = 0, THE SOLUTION *)
  (* IS ONE MEMBER OF A CONTINUUM: EVERY SOLUTION IS COMPUTED AND EACH       *)
  (* CONTINUUM'S NEAREST MEMBER TAKEN                                        *)
  IF ACHSE1_VZ (ZIEL, SIGMA) THEN RC_FAST := TE_KEINE_KONV
  ELSE RC_FAST := IK_LOESEN_BEGRENZT (G, ZIEL, G_ALT, TRUE, SOL);
  ITER := 0;
  IF RC_FAST = TE_OK THEN ITER := SOL.ITER;
  IF (RC_FAST = TE_OK) AND NOT (ABS (SOL.S5) <= G.EPS_WRIST) THEN
    BEGIN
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
    AUS := MITGLIED (G, L.LISTE[K], G_ALT, MK_ALT, SIGMA);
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
    SIGMA :REAL;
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
    IF NOT ACHSE1_VZ (R2, SIGMA) THEN SIGMA := 0.0;
    FOR K := 1 TO L.LEN DO
    BEGIN
      SOL[K] := MITGLIED (TRAFO_GLOBAL[KIN], L.LISTE[K], G_ALT, MK_A, SIGMA);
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
  KONSTANTE_PRUEFEN ('JAC_ROUNDING', JAC_ROUNDING, $3D3C25C268497682);
  KONSTANTE_PRUEFEN ('CERT_WEIGHTS[2]', CERT_WEIGHTS[2], $3FD3333333333333);
  KONSTANTE_PRUEFEN ('CERT_WEIGHTS[3]', CERT_WEIGHTS[3], $3FB999999999999A);
  KONSTANTE_PRUEFEN ('SMALL_ANGLE_MAX_RAD', SMALL_ANGLE_MAX_RAD, $3FD0000000000000);
  KONSTANTE_PRUEFEN ('FAR_TURN_TRACE', FAR_TURN_TRACE, $3FF0000000000000);
  KONSTANTE_PRUEFEN ('SIN_K3', SIN_K3, $BFC5555555555555);
  KONSTANTE_PRUEFEN ('SIN_K5', SIN_K5, $3F81111111111111);
  KONSTANTE_PRUEFEN ('SIN_K7', SIN_K7, $BF2A01A01A01A01A);
  KONSTANTE_PRUEFEN ('SIN_K9', SIN_K9, $3EC71DE3A556C734);
  KONSTANTE_PRUEFEN ('SIN_K11', SIN_K11, $BE5AE64567F544E4);
  KONSTANTE_PRUEFEN ('SIN_K13', SIN_K13, $3DE6124613A86D09);
  KONSTANTE_PRUEFEN ('COS_K2', COS_K2, $BFE0000000000000);
  KONSTANTE_PRUEFEN ('COS_K4', COS_K4, $3FA5555555555555);
  KONSTANTE_PRUEFEN ('COS_K6', COS_K6, $BF56C16C16C16C17);
  KONSTANTE_PRUEFEN ('COS_K8', COS_K8, $3EFA01A01A01A01A);
  KONSTANTE_PRUEFEN ('COS_K10', COS_K10, $BE927E4FB7789F5C);
  KONSTANTE_PRUEFEN ('COS_K12', COS_K12, $3E21EED8EFF8D898);
  KONSTANTE_PRUEFEN ('COS_K14', COS_K14, $BDA93974A8C07C9D);
  KONSTANTE_PRUEFEN ('FD_NOISE_MM', FD_NOISE_MM, $3DDB7CDFD9D7BDBB);
  KONSTANTE_PRUEFEN ('RADIUS_SAFETY', RADIUS_SAFETY, $3FECCCCCCCCCCCCD);
  KONSTANTE_PRUEFEN ('LOCAL_SPAN', LOCAL_SPAN, $3FF999999999999A);
  KONSTANTE_PRUEFEN ('OTHER_ROOT_SLACK_RAD', OTHER_ROOT_SLACK_RAD, $3EB0C6F7A0B5ED8D);
  KONSTANTE_PRUEFEN ('SQRT_2_D', SQRT_2_D, $3FF6A09E667F3BCD);
  KONSTANTE_PRUEFEN ('STERN', STERN, $BFD5555555555555);
END.
