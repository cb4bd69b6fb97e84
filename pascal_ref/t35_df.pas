(*============================================================================*)
(* T35_DF: the drive functions DF_LIN and DF_CIRC of the CP generator, and    *)
(* the trapezoidal time law, in the Bosch style of unit T35.                  *)
(*                                                                            *)
(* The seed's chapter 4 (after R. P. Paul, 1981): T_POS(R) = T_POS1 * DF(R),  *)
(* DF(R) = TR(R) * RA(R) * RO(R). Equations (52), (55) and (68) are used as   *)
(* rederived (docs/cp-motion.md): PSI where the transcription has PHI, the    *)
(* cosine of PHI next to its sine, ATAN2 for THETA and PHI.                   *)
(*                                                                            *)
(* Operation for operation the Rust core (crates/rho3-t35/src/df_lin.rs,      *)
(* df_circ.rs, timelaw.rs): the Rust test tests/df_golden.rs compares every   *)
(* sample within 1e-9.                                                        *)
(*============================================================================*)
UNIT T35_DF;

INTERFACE

USES T35;

CONST
  EPS_DF_AXIS     = 1.0E-13;  (* |SIN THETA| BELOW WHICH PSI IS UNDEFINED     *)
  EPS_CIRC_REL    = 1.0E-5;   (* CIRCLE REFUSALS, OF THE LARGEST DISTANCE     *)
  EPS_CIRC_ABS_MM = 1.0E-6;   (* ALL THREE POINTS WITHIN THIS: COINCIDENT     *)

  ORI_VAR      = 0;
  ORI_CONSTANT = 1;
  ORI_JOINT    = 2;
  ORI_PATH     = 3;

  CIRC_OK         = 0;
  CIRC_COINCIDENT = 1;
  CIRC_COLINEAR   = 2;

TYPE
  TLIN_PARAM = RECORD
    X, Y, Z, PSI, THETA, PHI :REAL;
  END;

  TCIRC_PARAM = RECORD
    T1, T1_INV :THOMO_TRAMA;
    CENTER, U, W, NORMAL :TPOS_VEKTOR;
    RADIUS, ANGLE, AUX_ANGLE :REAL;
    ORI :INTEGER;
    ROT :TLIN_PARAM;
  END;

  (* TRAPEZOID ON R: ACCELERATION ACC, CRUISE VEL, DECELERATION DEC (1/S..) *)
  TTRAPEZ = RECORD
    VEL, ACC, DEC, TA, TC, TD, DAUER :REAL;
    ZYKLEN :LONGINT;   (* N = CEIL(T/DT) *)
    IPO, SCALE :REAL;
  END;

PROCEDURE LIN_PARAMS (CONST T1, T2 :THOMO_TRAMA; VAR P :TLIN_PARAM);
FUNCTION PAUL_ROT (CONST P :TLIN_PARAM; R :REAL) :TDREH_MATRIX;
PROCEDURE DF_LIN (CONST P :TLIN_PARAM; ORI :INTEGER; R :REAL; VAR DF :THOMO_TRAMA);
FUNCTION CIRC_PARAMS (CONST T1 :THOMO_TRAMA; CONST AUX :TPOS_VEKTOR;
                      CONST T2 :THOMO_TRAMA; ORI :INTEGER; VAR C :TCIRC_PARAM) :INTEGER;
PROCEDURE CIRC_POSE (CONST C :TCIRC_PARAM; R :REAL; VAR T :THOMO_TRAMA);
PROCEDURE DF_CIRC (CONST C :TCIRC_PARAM; R :REAL; VAR DF :THOMO_TRAMA);
FUNCTION LIN_LENGTH (CONST P :TLIN_PARAM) :REAL;
(* THE TRAPEZOID OF THE CHANNELS (EXTENT, V, A, D); N CHANNELS IN 1..8      *)
PROCEDURE TRAPEZ_PLAN (N :INTEGER; CONST EXT, V, A, D :ARRAY OF REAL;
                       OVERRIDE_PCT, IPO :REAL; VAR TZ :TTRAPEZ);
FUNCTION TRAPEZ_R (CONST TZ :TTRAPEZ; K :LONGINT) :REAL;
(* FRAME FROM X, Y, Z (MM) AND O, A, T (DEG) *)
FUNCTION FRAME_XYZ_OAT (X, Y, Z, O, A, T :REAL) :THOMO_TRAMA;

IMPLEMENTATION

USES MATH;

CONST EPS_EXTENT = 1.0E-12;

FUNCTION DOT (CONST A, B :TPOS_VEKTOR) :REAL;
BEGIN
  DOT := A.VEC[1]*B.VEC[1] + A.VEC[2]*B.VEC[2] + A.VEC[3]*B.VEC[3];
END;

FUNCTION DIV3 (CONST A :TPOS_VEKTOR; S :REAL) :TPOS_VEKTOR;
VAR C :TPOS_VEKTOR;
BEGIN
  C.VEC[1] := A.VEC[1] / S;
  C.VEC[2] := A.VEC[2] / S;
  C.VEC[3] := A.VEC[3] / S;
  DIV3 := C;
END;

FUNCTION COL (CONST M :TDREH_MATRIX; J :INTEGER) :TPOS_VEKTOR;
VAR C :TPOS_VEKTOR;
BEGIN
  C.VEC[1] := M.MAT[1,J];
  C.VEC[2] := M.MAT[2,J];
  C.VEC[3] := M.MAT[3,J];
  COL := C;
END;

FUNCTION FROM_COLS (CONST N, O, A :TPOS_VEKTOR) :TDREH_MATRIX;
VAR M :TDREH_MATRIX;
    I :INTEGER;
BEGIN
  FOR I := 1 TO 3 DO
  BEGIN
    M.MAT[I,1] := N.VEC[I];
    M.MAT[I,2] := O.VEC[I];
    M.MAT[I,3] := A.VEC[I];
  END;
  FROM_COLS := M;
END;

FUNCTION FRAME_INV_DF (CONST A :THOMO_TRAMA) :THOMO_TRAMA;
VAR F :THOMO_TRAMA;
    Q :TPOS_VEKTOR;
    I, J :INTEGER;
BEGIN
  FOR I := 1 TO 3 DO
    FOR J := 1 TO 3 DO
      F.ORI.MAT[I,J] := A.ORI.MAT[J,I];
  Q := MAT_VEC (F.ORI, A.POS);
  F.POS.VEC[1] := -Q.VEC[1];
  F.POS.VEC[2] := -Q.VEC[2];
  F.POS.VEC[3] := -Q.VEC[3];
  FRAME_INV_DF := F;
END;

FUNCTION FRAME_XYZ_OAT (X, Y, Z, O, A, T :REAL) :THOMO_TRAMA;
VAR F :THOMO_TRAMA;
    D :REAL;
BEGIN
  D := DEG_TO_RAD;
  F.ORI := ROT_OAT (O * D, A * D, T * D);
  F.POS.VEC[1] := X;
  F.POS.VEC[2] := Y;
  F.POS.VEC[3] := Z;
  FRAME_XYZ_OAT := F;
END;

(* ROTATION BY ANGLE ABOUT THE UNIT AXIS K (RODRIGUES IN PAUL'S FORM)        *)
FUNCTION ROT_AXIS (CONST K :TPOS_VEKTOR; ANGLE :REAL) :TDREH_MATRIX;
VAR S, C, V, X, Y, Z :REAL;
    M :TDREH_MATRIX;
BEGIN
  S := SIN_R (ANGLE);
  C := COS_R (ANGLE);
  V := 1.0 - C;
  X := K.VEC[1]; Y := K.VEC[2]; Z := K.VEC[3];
  M.MAT[1,1] := X*X*V + C;   M.MAT[1,2] := X*Y*V - Z*S; M.MAT[1,3] := X*Z*V + Y*S;
  M.MAT[2,1] := X*Y*V + Z*S; M.MAT[2,2] := Y*Y*V + C;   M.MAT[2,3] := Y*Z*V - X*S;
  M.MAT[3,1] := X*Z*V - Y*S; M.MAT[3,2] := Y*Z*V + X*S; M.MAT[3,3] := Z*Z*V + C;
  ROT_AXIS := M;
END;

(* EQ. (63)-(68): THE PARAMETERS FROM T_POS1^-1 * T_POS2                     *)
PROCEDURE LIN_PARAMS (CONST T1, T2 :THOMO_TRAMA; VAR P :TLIN_PARAM);
VAR N1, O1, A1, N2, O2, A2, DP :TPOS_VEKTOR;
    NA, OA, AA, H, SP, CP, ST, CT, V, K1, K2, K3, S_PHI, C_PHI :REAL;
BEGIN
  N1 := COL (T1.ORI, 1); O1 := COL (T1.ORI, 2); A1 := COL (T1.ORI, 3);
  N2 := COL (T2.ORI, 1); O2 := COL (T2.ORI, 2); A2 := COL (T2.ORI, 3);
  DP := VEC_SUB (T2.POS, T1.POS);
  P.X := DOT (N1, DP);
  P.Y := DOT (O1, DP);
  P.Z := DOT (A1, DP);
  NA := DOT (N1, A2);
  OA := DOT (O1, A2);
  AA := DOT (A1, A2);
  H := SQRT (NA*NA + OA*OA);
  IF H > EPS_DF_AXIS THEN
  BEGIN
    P.PSI := ATAN2_R (OA, NA);
    P.THETA := ATAN2_R (H, AA);
  END
  ELSE IF AA > 0.0 THEN
  BEGIN
    P.PSI := 0.0;
    P.THETA := 0.0;
  END
  ELSE
  BEGIN
    (* HALF TURN: RA(PI) WITH PHI = 0 HAS N1.N2 = -COS 2PSI, O1.N2 = -SIN 2PSI *)
    P.PSI := 0.5 * ATAN2_R (-DOT (O1, N2), -DOT (N1, N2));
    P.THETA := PI_D;
  END;
  SP := SIN_R (P.PSI);
  CP := COS_R (P.PSI);
  ST := SIN_R (P.THETA);
  CT := COS_R (P.THETA);
  V := 1.0 - CT;
  K1 := -SP * CP * V;
  K2 := CP * CP * V + CT;
  K3 := -SP * ST;
  S_PHI := K1 * DOT (N1, N2) + K2 * DOT (O1, N2) + K3 * DOT (A1, N2);
  C_PHI := K1 * DOT (N1, O2) + K2 * DOT (O1, O2) + K3 * DOT (A1, O2);
  P.PHI := ATAN2_R (S_PHI, C_PHI);
END;

FUNCTION LIN_LENGTH (CONST P :TLIN_PARAM) :REAL;
BEGIN
  LIN_LENGTH := SQRT (P.X*P.X + P.Y*P.Y + P.Z*P.Z);
END;

(* EQ. (52)-(61), CORRECTED: COLUMNS O AND A, N = O X A                     *)
FUNCTION PAUL_ROT (CONST P :TLIN_PARAM; R :REAL) :TDREH_MATRIX;
VAR SP, CP, SRT, CRT, V, SRF, CRF :REAL;
    N, O, A :TPOS_VEKTOR;
BEGIN
  SP := SIN_R (P.PSI);
  CP := COS_R (P.PSI);
  SRT := SIN_R (R * P.THETA);
  CRT := COS_R (R * P.THETA);
  V := 1.0 - CRT;
  SRF := SIN_R (R * P.PHI);
  CRF := COS_R (R * P.PHI);
  O.VEC[1] := -SRF * (SP*SP*V + CRT) + CRF * (-SP*CP*V);
  O.VEC[2] := -SRF * (-SP*CP*V) + CRF * (CP*CP*V + CRT);
  O.VEC[3] := -SRF * (-CP*SRT) + CRF * (-SP*SRT);
  A.VEC[1] := CP * SRT;
  A.VEC[2] := SP * SRT;
  A.VEC[3] := CRT;
  N := KREUZ (O, A);
  PAUL_ROT := FROM_COLS (N, O, A);
END;

PROCEDURE DF_LIN (CONST P :TLIN_PARAM; ORI :INTEGER; R :REAL; VAR DF :THOMO_TRAMA);
VAR I, J :INTEGER;
BEGIN
  IF (ORI = ORI_VAR) OR (ORI = ORI_PATH) THEN
    DF.ORI := PAUL_ROT (P, R)
  ELSE
    FOR I := 1 TO 3 DO
      FOR J := 1 TO 3 DO
        IF I = J THEN DF.ORI.MAT[I,J] := 1.0 ELSE DF.ORI.MAT[I,J] := 0.0;
  DF.POS.VEC[1] := R * P.X;
  DF.POS.VEC[2] := R * P.Y;
  DF.POS.VEC[3] := R * P.Z;
END;

FUNCTION ANGLE_OF (CONST C, U, W, Q :TPOS_VEKTOR) :REAL;
VAR D :TPOS_VEKTOR;
    A :REAL;
BEGIN
  D := VEC_SUB (Q, C);
  A := ATAN2_R (DOT (W, D), DOT (U, D));
  IF A < 0.0 THEN A := A + 2.0 * PI_D;
  ANGLE_OF := A;
END;

FUNCTION CIRC_PARAMS (CONST T1 :THOMO_TRAMA; CONST AUX :TPOS_VEKTOR;
                      CONST T2 :THOMO_TRAMA; ORI :INTEGER; VAR C :TCIRC_PARAM) :INTEGER;
VAR A, B, E, NX, M, Q, D1 :TPOS_VEKTOR;
    LA, LB, LE, L, NN, S :REAL;
    START, ENDE :THOMO_TRAMA;
BEGIN
  A := VEC_SUB (AUX, T1.POS);
  B := VEC_SUB (T2.POS, T1.POS);
  E := VEC_SUB (T2.POS, AUX);
  LA := VEC_NORM (A); LB := VEC_NORM (B); LE := VEC_NORM (E);
  L := MAX (MAX (LA, LB), LE);
  IF (L <= EPS_CIRC_ABS_MM) OR (MIN (MIN (LA, LB), LE) < EPS_CIRC_REL * L) THEN
  BEGIN
    CIRC_PARAMS := CIRC_COINCIDENT;
    EXIT;
  END;
  NX := KREUZ (A, B);
  NN := VEC_NORM (NX);
  IF NN / L < EPS_CIRC_REL * L THEN
  BEGIN
    CIRC_PARAMS := CIRC_COLINEAR;
    EXIT;
  END;
  M.VEC[1] := LA*LA*B.VEC[1] - LB*LB*A.VEC[1];
  M.VEC[2] := LA*LA*B.VEC[2] - LB*LB*A.VEC[2];
  M.VEC[3] := LA*LA*B.VEC[3] - LB*LB*A.VEC[3];
  Q := KREUZ (M, NX);
  S := 2.0 * NN * NN;
  C.CENTER.VEC[1] := T1.POS.VEC[1] + Q.VEC[1] / S;
  C.CENTER.VEC[2] := T1.POS.VEC[2] + Q.VEC[2] / S;
  C.CENTER.VEC[3] := T1.POS.VEC[3] + Q.VEC[3] / S;
  D1 := VEC_SUB (T1.POS, C.CENTER);
  C.RADIUS := VEC_NORM (D1);
  C.U := DIV3 (D1, C.RADIUS);
  C.NORMAL := DIV3 (NX, NN);
  C.W := KREUZ (C.NORMAL, C.U);
  C.ANGLE := ANGLE_OF (C.CENTER, C.U, C.W, T2.POS);
  C.AUX_ANGLE := ANGLE_OF (C.CENTER, C.U, C.W, AUX);
  START.ORI := T1.ORI;
  START.POS := VEC3 (0.0, 0.0, 0.0);
  ENDE.POS := VEC3 (0.0, 0.0, 0.0);
  IF ORI = ORI_PATH THEN
    ENDE.ORI := MAT_MUL (ROT_AXIS (C.NORMAL, -C.ANGLE), T2.ORI)
  ELSE IF ORI = ORI_VAR THEN
    ENDE.ORI := T2.ORI
  ELSE
    ENDE.ORI := T1.ORI;
  LIN_PARAMS (START, ENDE, C.ROT);
  C.ROT.X := 0.0; C.ROT.Y := 0.0; C.ROT.Z := 0.0;
  C.T1 := T1;
  C.T1_INV := FRAME_INV_DF (T1);
  C.ORI := ORI;
  CIRC_PARAMS := CIRC_OK;
END;

PROCEDURE CIRC_POSE (CONST C :TCIRC_PARAM; R :REAL; VAR T :THOMO_TRAMA);
VAR S, K :REAL;
    I :INTEGER;
BEGIN
  S := SIN_R (R * C.ANGLE);
  K := COS_R (R * C.ANGLE);
  FOR I := 1 TO 3 DO
    T.POS.VEC[I] := C.CENTER.VEC[I] + C.RADIUS * (K * C.U.VEC[I] + S * C.W.VEC[I]);
  IF C.ORI = ORI_PATH THEN
    T.ORI := MAT_MUL (ROT_AXIS (C.NORMAL, R * C.ANGLE), MAT_MUL (C.T1.ORI, PAUL_ROT (C.ROT, R)))
  ELSE IF C.ORI = ORI_VAR THEN
    T.ORI := MAT_MUL (C.T1.ORI, PAUL_ROT (C.ROT, R))
  ELSE
    T.ORI := C.T1.ORI;
END;

PROCEDURE DF_CIRC (CONST C :TCIRC_PARAM; R :REAL; VAR DF :THOMO_TRAMA);
VAR T :THOMO_TRAMA;
    I, J :INTEGER;
BEGIN
  IF R = 0.0 THEN
  BEGIN
    FOR I := 1 TO 3 DO
    BEGIN
      FOR J := 1 TO 3 DO
        IF I = J THEN DF.ORI.MAT[I,J] := 1.0 ELSE DF.ORI.MAT[I,J] := 0.0;
      DF.POS.VEC[I] := 0.0;
    END;
    EXIT;
  END;
  CIRC_POSE (C, R, T);
  DF := FRAME_MUL (C.T1_INV, T);
END;

(* TIMELAW.RS, PROFILE TRAPEZOID: R'S LIMITS ARE THE TIGHTEST V/E, A/E, D/E *)
PROCEDURE TRAPEZ_PLAN (N :INTEGER; CONST EXT, V, A, D :ARRAY OF REAL;
                       OVERRIDE_PCT, IPO :REAL; VAR TZ :TTRAPEZ);
VAR I :INTEGER;
    VV, AA, DD, OV, DIST, PEAK, NC :REAL;
BEGIN
  OV := OVERRIDE_PCT / 100.0;
  VV := INFINITY; AA := INFINITY; DD := INFINITY;
  FOR I := 0 TO N - 1 DO
    IF EXT[I] > EPS_EXTENT THEN
    BEGIN
      VV := MIN (VV, V[I] * OV / EXT[I]);
      AA := MIN (AA, A[I] / EXT[I]);
      DD := MIN (DD, D[I] / EXT[I]);
    END;
  TZ.IPO := IPO;
  IF ISINFINITE (VV) THEN
  BEGIN
    TZ.VEL := 0.0; TZ.ACC := 0.0; TZ.DEC := 0.0;
    TZ.TA := 0.0; TZ.TC := 0.0; TZ.TD := 0.0; TZ.DAUER := 0.0;
    TZ.ZYKLEN := 0; TZ.SCALE := 1.0;
    EXIT;
  END;
  DIST := 0.5 * VV * (VV / AA + VV / DD);
  IF DIST <= 1.0 THEN
  BEGIN
    PEAK := VV;
    TZ.TC := MAX ((1.0 - DIST) / PEAK, 0.0);
  END
  ELSE
  BEGIN
    PEAK := SQRT (2.0 * AA * DD / (AA + DD));
    TZ.TC := 0.0;
  END;
  TZ.VEL := PEAK; TZ.ACC := AA; TZ.DEC := DD;
  TZ.TA := PEAK / AA;
  TZ.TD := PEAK / DD;
  TZ.DAUER := TZ.TA + TZ.TC + TZ.TD;
  NC := CEIL (TZ.DAUER / IPO);
  IF NC < 1.0 THEN NC := 1.0;
  TZ.ZYKLEN := TRUNC (NC);
  TZ.SCALE := TZ.DAUER / (TZ.ZYKLEN * IPO);
END;

FUNCTION TRAPEZ_R (CONST TZ :TTRAPEZ; K :LONGINT) :REAL;
VAR T, TT :REAL;
BEGIN
  IF K >= TZ.ZYKLEN THEN
  BEGIN
    TRAPEZ_R := 1.0;
    EXIT;
  END;
  T := K * TZ.IPO * TZ.SCALE;
  IF T >= TZ.DAUER THEN TRAPEZ_R := 1.0
  ELSE IF T <= 0.0 THEN TRAPEZ_R := 0.0
  ELSE IF T < TZ.TA THEN TRAPEZ_R := 0.5 * TZ.ACC * T * T
  ELSE IF T < TZ.TA + TZ.TC THEN
    TRAPEZ_R := 0.5 * TZ.VEL * TZ.TA + TZ.VEL * (T - TZ.TA)
  ELSE
  BEGIN
    TT := MIN (TZ.DAUER - T, TZ.TD);
    TRAPEZ_R := 1.0 - 0.5 * TZ.DEC * TT * TT;
  END;
END;

END.
