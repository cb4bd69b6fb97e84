(*============================================================================*)
(* t35_df_golden: golden files of the CP generator from the Pascal reference. *)
(*                                                                            *)
(*   t35_df_golden OUT_DIR MD.toml                                            *)
(*                                                                            *)
(* Writes, from a fixed seed (SplitMix64, as t35_points):                     *)
(*   OUT_DIR/df_lin.csv   DF_LIN over random and degenerate segments, 9 r's   *)
(*   OUT_DIR/df_circ.csv  DF_CIRC over random circles (arcs to 340 deg) and   *)
(*                        the refusals (colinear, coincident, 1e-8 apart)     *)
(*   OUT_DIR/cp_moves_def.csv, OUT_DIR/cp_moves.csv                           *)
(*                        a few whole CP moves on MD.toml (KIN 1): the        *)
(*                        trapezoid's r, T_POS(r) as RK, RTRANP35 seeded with *)
(*                        the previous cycle's MK, every IPO cycle            *)
(* tests/df_golden.rs recomputes every row with the Rust core (within 1e-9).  *)
(*============================================================================*)
PROGRAM T35_DF_GOLDEN;

USES SYSUTILS, MATH, T35, T35_MATH, T35_IO, T35_DF;

CONST
  TWO_M53 = 1.0 / 9007199254740992.0;
  N_LIN   = 400;
  N_CIRC  = 300;
  N_R     = 9;

VAR STATE :QWORD;
    OUT_DIR :ANSISTRING;
    INFO :TMD_INFO;
    F :TEXT;
    BUF :ARRAY [0..65535] OF CHAR;

{$PUSH}{$Q-}{$R-}
FUNCTION NEXT64 :QWORD;
VAR Z :QWORD;
BEGIN
  STATE := STATE + QWORD ($9E3779B97F4A7C15);
  Z := STATE;
  Z := (Z XOR (Z SHR 30)) * QWORD ($BF58476D1CE4E5B9);
  Z := (Z XOR (Z SHR 27)) * QWORD ($94D049BB133111EB);
  NEXT64 := Z XOR (Z SHR 31);
END;
{$POP}

FUNCTION UNI (A, B :REAL) :REAL;
BEGIN
  UNI := A + (B - A) * ((NEXT64 SHR 11) * TWO_M53);
END;

PROCEDURE W (X :REAL);
BEGIN
  WRITE (F, ',', FMT_R (X));
END;

PROCEDURE OPEN_OUT (CONST NAME, HEADER :ANSISTRING);
BEGIN
  ASSIGN (F, OUT_DIR + '/' + NAME);
  REWRITE (F);
  SETTEXTBUF (F, BUF);
  WRITELN (F, HEADER);
END;

PROCEDURE W_FRAME (CONST D :THOMO_TRAMA);
VAR I, J :INTEGER;
BEGIN
  FOR I := 1 TO 3 DO
    FOR J := 1 TO 3 DO
      W (D.ORI.MAT[I,J]);
  FOR I := 1 TO 3 DO W (D.POS.VEC[I]);
END;

CONST
  R_VALUES :ARRAY [1..N_R] OF REAL = (0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0);
  DF_COLS = ',d11,d12,d13,d21,d22,d23,d31,d32,d33,dx,dy,dz';
  ORI_NAME :ARRAY [0..3] OF STRING[8] = ('var', 'constant', 'joint', 'path');

(*--------------------------------------------------------------------------*)
PROCEDURE LIN_ROW (CONST ID :ANSISTRING; CONST A, B :ARRAY OF REAL; ORI :INTEGER);
VAR T1, T2, D :THOMO_TRAMA;
    P :TLIN_PARAM;
    K, I :INTEGER;
BEGIN
  T1 := FRAME_XYZ_OAT (A[0], A[1], A[2], A[3], A[4], A[5]);
  T2 := FRAME_XYZ_OAT (B[0], B[1], B[2], B[3], B[4], B[5]);
  LIN_PARAMS (T1, T2, P);
  FOR K := 1 TO N_R DO
  BEGIN
    DF_LIN (P, ORI, R_VALUES[K], D);
    WRITE (F, ID, '-r', K - 1, ',', ORI_NAME[ORI]);
    FOR I := 0 TO 5 DO W (A[I]);
    FOR I := 0 TO 5 DO W (B[I]);
    W (R_VALUES[K]);
    W (P.X); W (P.Y); W (P.Z); W (P.PSI); W (P.THETA); W (P.PHI);
    W_FRAME (D);
    WRITELN (F);
  END;
END;

PROCEDURE RANDOM_POSE (VAR A :ARRAY OF REAL);
BEGIN
  A[0] := UNI (-1500.0, 1500.0);
  A[1] := UNI (-1500.0, 1500.0);
  A[2] := UNI (0.0, 2000.0);
  A[3] := UNI (-180.0, 180.0);
  A[4] := UNI (-90.0, 90.0);
  A[5] := UNI (-180.0, 180.0);
END;

PROCEDURE GEN_LIN;
VAR A, B :ARRAY [0..5] OF REAL;
    I, J :INTEGER;
    ID :ANSISTRING;
BEGIN
  OPEN_OUT ('df_lin.csv', 'id,ori,x1,y1,z1,o1,a1,t1,x2,y2,z2,o2,a2,t2,r,'
            + 'p_x,p_y,p_z,p_psi,p_theta,p_phi' + DF_COLS);
  STATE := QWORD (20260001);
  FOR I := 1 TO N_LIN DO
  BEGIN
    RANDOM_POSE (A);
    RANDOM_POSE (B);
    ID := 'lin' + FORMAT ('%.4d', [I]);
    LIN_ROW (ID, A, B, ORI_VAR);
    IF I MOD 8 = 0 THEN LIN_ROW (ID + 'c', A, B, ORI_CONSTANT);
  END;
  (* the degenerate cases of docs/cp-motion.md *)
  A[0] := 1000.0; A[1] := 200.0; A[2] := 1200.0; A[3] := 30.0; A[4] := 20.0; A[5] := -40.0;
  B := A; B[0] := 1500.0; B[1] := -300.0; B[2] := 900.0;
  LIN_ROW ('translation', A, B, ORI_VAR);
  B := A; B[3] := 100.0; B[4] := -10.0; B[5] := 120.0;
  LIN_ROW ('rotation', A, B, ORI_VAR);
  LIN_ROW ('zero', A, A, ORI_VAR);
  FOR J := 0 TO 5 DO BEGIN A[J] := 0.0; B[J] := 0.0; END;
  A[0] := 800.0; A[2] := 1000.0; B[0] := 1200.0; B[2] := 1000.0; B[5] := 180.0;
  LIN_ROW ('flip-t', A, B, ORI_VAR);
  B[3] := 90.0;
  LIN_ROW ('flip-ot', A, B, ORI_VAR);
  B[3] := 0.0; B[4] := 0.0; B[5] := 0.0; A[5] := -180.0; B[4] := 0.0;
  LIN_ROW ('flip-back', A, B, ORI_VAR);
  CLOSE (F);
END;

(*--------------------------------------------------------------------------*)
PROCEDURE CIRC_CASE (CONST ID :ANSISTRING; CONST A :ARRAY OF REAL; CONST AUX :TPOS_VEKTOR;
                     CONST B :ARRAY OF REAL; ORI :INTEGER);
VAR T1, T2, D :THOMO_TRAMA;
    C :TCIRC_PARAM;
    K, I, CODE, KMAX :INTEGER;
BEGIN
  T1 := FRAME_XYZ_OAT (A[0], A[1], A[2], A[3], A[4], A[5]);
  T2 := FRAME_XYZ_OAT (B[0], B[1], B[2], B[3], B[4], B[5]);
  CODE := CIRC_PARAMS (T1, AUX, T2, ORI, C);
  IF CODE = CIRC_OK THEN KMAX := N_R ELSE KMAX := 1;
  FOR K := 1 TO KMAX DO
  BEGIN
    WRITE (F, ID, '-r', K - 1, ',', ORI_NAME[ORI]);
    FOR I := 0 TO 5 DO W (A[I]);
    FOR I := 1 TO 3 DO W (AUX.VEC[I]);
    FOR I := 0 TO 5 DO W (B[I]);
    WRITE (F, ',', CODE);
    IF CODE = CIRC_OK THEN
    BEGIN
      W (R_VALUES[K]);
      FOR I := 1 TO 3 DO W (C.CENTER.VEC[I]);
      W (C.RADIUS); W (C.ANGLE); W (C.AUX_ANGLE);
      DF_CIRC (C, R_VALUES[K], D);
      W_FRAME (D);
    END
    ELSE
      FOR I := 1 TO 19 DO W (0.0);
    WRITELN (F);
  END;
END;

PROCEDURE GEN_CIRC;
VAR A, B :ARRAY [0..5] OF REAL;
    CEN, N, U, V, AUX :TPOS_VEKTOR;
    I, J :INTEGER;
    RAD, ALPHA, BETA, TH, PH, L :REAL;
    ID :ANSISTRING;

  FUNCTION ON_CIRCLE (ANG :REAL) :TPOS_VEKTOR;
  VAR P :TPOS_VEKTOR;
      K :INTEGER;
  BEGIN
    FOR K := 1 TO 3 DO
      P.VEC[K] := CEN.VEC[K] + RAD * (COS_R (ANG) * U.VEC[K] + SIN_R (ANG) * V.VEC[K]);
    ON_CIRCLE := P;
  END;

BEGIN
  OPEN_OUT ('df_circ.csv', 'id,ori,x1,y1,z1,o1,a1,t1,xa,ya,za,x2,y2,z2,o2,a2,t2,code,r,'
            + 'cx,cy,cz,radius,angle,aux_angle' + DF_COLS);
  STATE := QWORD (20260002);
  FOR I := 1 TO N_CIRC DO
  BEGIN
    CEN := VEC3 (UNI (-800.0, 800.0), UNI (-800.0, 800.0), UNI (500.0, 1500.0));
    RAD := UNI (100.0, 1200.0);
    (* a random plane: normal from two angles, u and v orthonormal in it *)
    TH := UNI (0.0, PI);
    PH := UNI (-PI, PI);
    N := VEC3 (SIN_R (TH) * COS_R (PH), SIN_R (TH) * SIN_R (PH), COS_R (TH));
    IF ABS (N.VEC[3]) < 0.9 THEN U := VEC3 (-N.VEC[2], N.VEC[1], 0.0)
    ELSE U := VEC3 (0.0, -N.VEC[3], N.VEC[2]);
    L := SQRT (U.VEC[1]*U.VEC[1] + U.VEC[2]*U.VEC[2] + U.VEC[3]*U.VEC[3]);
    FOR J := 1 TO 3 DO U.VEC[J] := U.VEC[J] / L;
    V.VEC[1] := N.VEC[2]*U.VEC[3] - N.VEC[3]*U.VEC[2];
    V.VEC[2] := N.VEC[3]*U.VEC[1] - N.VEC[1]*U.VEC[3];
    V.VEC[3] := N.VEC[1]*U.VEC[2] - N.VEC[2]*U.VEC[1];
    ALPHA := UNI (10.0, 340.0) * PI / 180.0;
    BETA := UNI (0.1, 0.9) * ALPHA;
    AUX := ON_CIRCLE (BETA);
    RANDOM_POSE (A);
    RANDOM_POSE (B);
    WITH ON_CIRCLE (0.0) DO BEGIN A[0] := VEC[1]; A[1] := VEC[2]; A[2] := VEC[3]; END;
    WITH ON_CIRCLE (ALPHA) DO BEGIN B[0] := VEC[1]; B[1] := VEC[2]; B[2] := VEC[3]; END;
    ID := 'circ' + FORMAT ('%.4d', [I]);
    CIRC_CASE (ID, A, AUX, B, ORI_PATH);
    IF I MOD 5 = 0 THEN CIRC_CASE (ID + 'v', A, AUX, B, ORI_VAR);
    IF I MOD 10 = 0 THEN CIRC_CASE (ID + 'c', A, AUX, B, ORI_CONSTANT);
  END;
  (* refusals *)
  FOR J := 0 TO 5 DO BEGIN A[J] := 0.0; B[J] := 0.0; END;
  A[0] := 1000.0; A[2] := 1000.0;
  B[0] := 1000.0; B[1] := 600.0; B[2] := 1000.0;
  CIRC_CASE ('colinear', A, VEC3 (1000.0, 300.0, 1000.0), B, ORI_PATH);
  CIRC_CASE ('colinear-1e-4', A, VEC3 (1000.0, 300.0, 1000.0001), B, ORI_PATH);
  CIRC_CASE ('coincident-1e-8', A, VEC3 (1000.0, 1.0E-8, 1000.0), B, ORI_PATH);
  CIRC_CASE ('coincident-end', A, VEC3 (1000.0, 600.00000001, 1000.0), B, ORI_PATH);
  CIRC_CASE ('almost-colinear', A, VEC3 (1000.0, 300.0, 1000.01), B, ORI_PATH);
  CLOSE (F);
END;

(*--------------------------------------------------------------------------*)
(* whole CP moves: start axes, target pose, auxiliary point (CIRC), mode,   *)
(* path v, a (mm/s, mm/s^2), ORI1 v, a and ORI2 v, a (deg/s, deg/s^2),      *)
(* override (percent), IPO cycle (s)                                        *)
CONST
  N_MOVES = 5;
TYPE
  TMOVE_DEF = RECORD
    ID :STRING[16];
    MK0 :ARRAY [0..5] OF REAL;
    TOP :ARRAY [0..5] OF REAL;
    CIRC :BOOLEAN;
    AUX0 :ARRAY [0..2] OF REAL;
    ORI :INTEGER;
    VP, AP, V1, A1, V2, A2, OV, IPO :REAL;
  END;
CONST
  MOVES :ARRAY [1..N_MOVES] OF TMOVE_DEF = (
    (ID: 'lin-var'; MK0: (10.0, 5.0, -10.0, 20.0, 40.0, -30.0);
     TOP: (-400.0, 1500.0, 900.0, 150.0, 10.0, -160.0); CIRC: FALSE; AUX0: (0.0, 0.0, 0.0);
     ORI: ORI_VAR; VP: 1000.0; AP: 2300.0; V1: 90.0; A1: 200.0; V2: 90.0; A2: 200.0;
     OV: 100.0; IPO: 0.012),
    (ID: 'lin-const'; MK0: (0.0, 10.0, 0.0, 0.0, 30.0, 0.0);
     TOP: (700.0, 1300.0, 700.0, 0.0, 0.0, 0.0); CIRC: FALSE; AUX0: (0.0, 0.0, 0.0);
     ORI: ORI_CONSTANT; VP: 800.0; AP: 2000.0; V1: 90.0; A1: 200.0; V2: 90.0; A2: 200.0;
     OV: 50.0; IPO: 0.004),
    (ID: 'circ-path'; MK0: (0.0, 0.0, 0.0, -90.0, 90.0, 0.0);
     TOP: (1200.0, 600.0, 1000.0, 30.0, 10.0, 180.0); CIRC: TRUE; AUX0: (900.0, 1300.0, 1200.0);
     ORI: ORI_PATH; VP: 1500.0; AP: 2300.0; V1: 90.0; A1: 150.0; V2: 90.0; A2: 150.0;
     OV: 100.0; IPO: 0.012),
    (ID: 'circ-var'; MK0: (-30.0, 10.0, -5.0, -90.0, 80.0, 10.0);
     TOP: (-300.0, 1600.0, 800.0, 100.0, 0.0, 170.0); CIRC: TRUE; AUX0: (400.0, 1700.0, 1000.0);
     ORI: ORI_VAR; VP: 1200.0; AP: 2300.0; V1: 60.0; A1: 100.0; V2: 60.0; A2: 100.0;
     OV: 80.0; IPO: 0.012),
    (ID: 'circ-long'; MK0: (0.0, 0.0, 0.0, -90.0, 90.0, 0.0);
     TOP: (0.0, 1330.0, 1211.0, 90.0, 0.0, 180.0); CIRC: TRUE; AUX0: (300.0, 1000.0, 1100.0);
     ORI: ORI_PATH; VP: 1000.0; AP: 2300.0; V1: 90.0; A1: 150.0; V2: 90.0; A2: 150.0;
     OV: 100.0; IPO: 0.012));

PROCEDURE GEN_CP;
VAR M, I, K, ITER, CODE, NCH :INTEGER;
    MK, RK :REALFELD;
    T1, T2, T :THOMO_TRAMA;
    P :TLIN_PARAM;
    C :TCIRC_PARAM;
    AUX :TPOS_VEKTOR;
    TZ :TTRAPEZ;
    EXT, VV, AA, DD :ARRAY [0..3] OF REAL;
    R, O, A, TT, D2R, R2D, LEN, TH, PH :REAL;
    OLD :ARRAY [0..2] OF REAL;
    SING :BOOLEAN;
    ID :ANSISTRING;
BEGIN
  D2R := PI / 180.0;
  R2D := 180.0 / PI;
  OPEN_OUT ('cp_moves_def.csv', 'id,mk1,mk2,mk3,mk4,mk5,mk6,rk1,rk2,rk3,rk4,rk5,rk6,circ,'
            + 'xa,ya,za,ori,v_path,a_path,v_ori1,a_ori1,v_ori2,a_ori2,override,ipo');
  FOR M := 1 TO N_MOVES DO
    WITH MOVES[M] DO
    BEGIN
      WRITE (F, ID);
      FOR I := 0 TO 5 DO W (MK0[I]);
      FOR I := 0 TO 5 DO W (TOP[I]);
      WRITE (F, ',', ORD (CIRC));
      FOR I := 0 TO 2 DO W (AUX0[I]);
      WRITE (F, ',', ORI_NAME[ORI]);
      W (VP); W (AP); W (V1); W (A1); W (V2); W (A2); W (OV); W (IPO);
      WRITELN (F);
    END;
  CLOSE (F);
  OPEN_OUT ('cp_moves.csv', 'id,trans_err,iter,r,rk1,rk2,rk3,rk4,rk5,rk6,'
            + 'mk1,mk2,mk3,mk4,mk5,mk6');
  FOR M := 1 TO N_MOVES DO
    WITH MOVES[M] DO
    BEGIN
      FOR I := 1 TO MAX_ACHS DO BEGIN MK[I] := 0.0; RK[I] := 0.0; END;
      FILLCHAR (C, SIZEOF (C), 0);
      FILLCHAR (P, SIZEOF (P), 0);
      FOR I := 0 TO 5 DO MK[I + 1] := MK0[I];
      VTRANP35 (MK, RK, 1);
      IF TRANS_ERR <> 0 THEN FAIL ('cp move ' + ID + ': start VTRAN failed');
      T1 := FRAME_XYZ_OAT (RK[1], RK[2], RK[3], RK[4], RK[5], RK[6]);
      T2 := FRAME_XYZ_OAT (TOP[0], TOP[1], TOP[2], TOP[3], TOP[4], TOP[5]);
      OLD[0] := RK[4]; OLD[1] := RK[5]; OLD[2] := RK[6];
      FOR I := 0 TO 3 DO BEGIN EXT[I] := 0.0; VV[I] := 1.0; AA[I] := 1.0; DD[I] := 1.0; END;
      IF CIRC THEN
      BEGIN
        AUX := VEC3 (AUX0[0], AUX0[1], AUX0[2]);
        IF CIRC_PARAMS (T1, AUX, T2, ORI, C) <> CIRC_OK THEN
          FAIL ('cp move ' + ID + ': no circle');
        LEN := C.RADIUS * C.ANGLE;
        TH := C.ROT.THETA; PH := C.ROT.PHI;
      END
      ELSE
      BEGIN
        LIN_PARAMS (T1, T2, P);
        LEN := LIN_LENGTH (P);
        TH := P.THETA; PH := P.PHI;
      END;
      EXT[0] := LEN; VV[0] := VP; AA[0] := AP; DD[0] := AP;
      NCH := 1;
      IF (ORI = ORI_VAR) OR (ORI = ORI_PATH) THEN
      BEGIN
        EXT[1] := ABS (TH) * R2D; VV[1] := V1; AA[1] := A1; DD[1] := A1;
        EXT[2] := ABS (PH) * R2D; VV[2] := V2; AA[2] := A2; DD[2] := A2;
        NCH := 3;
        IF CIRC AND (ORI = ORI_PATH) THEN
        BEGIN
          EXT[3] := C.ANGLE * R2D; VV[3] := V1; AA[3] := A1; DD[3] := A1;
          NCH := 4;
        END;
      END;
      TRAPEZ_PLAN (NCH, EXT, VV, AA, DD, OV, IPO, TZ);
      FOR K := 1 TO TZ.ZYKLEN DO
      BEGIN
        R := TRAPEZ_R (TZ, K);
        IF CIRC THEN CIRC_POSE (C, R, T)
        ELSE
        BEGIN
          DF_LIN (P, ORI, R, T);
          T := FRAME_MUL (T1, T);
        END;
        IF NOT OAT_FROM_ROT (T.ORI, OLD[0] * D2R, OLD[1] * D2R, OLD[2] * D2R,
                             TRAFO_GLOBAL[1].EPS_CA, O, A, TT, SING) THEN
          FAIL ('cp move ' + ID + ': degenerate target orientation');
        RK[1] := T.POS.VEC[1]; RK[2] := T.POS.VEC[2]; RK[3] := T.POS.VEC[3];
        RK[4] := O * R2D; RK[5] := A * R2D; RK[6] := TT * R2D;
        OLD[0] := RK[4]; OLD[1] := RK[5]; OLD[2] := RK[6];
        RTRANP35 (RK, MK, 1);
        CODE := TRANS_ERR;
        IF CODE = 0 THEN ITER := TRAFO_GLOBAL[1].IK_ITER ELSE ITER := 0;
        WRITE (F, ID, '-k', FORMAT ('%.4d', [K]), ',', CODE, ',', ITER);
        W (R);
        FOR I := 1 TO 6 DO W (RK[I]);
        FOR I := 1 TO 6 DO W (MK[I]);
        WRITELN (F);
        IF CODE <> 0 THEN BREAK;
      END;
    END;
  CLOSE (F);
END;

BEGIN
  SETEXCEPTIONMASK ([EXINVALIDOP, EXDENORMALIZED, EXZERODIVIDE, EXOVERFLOW,
                     EXUNDERFLOW, EXPRECISION]);
  IF PARAMCOUNT <> 2 THEN FAIL ('usage: t35_df_golden OUT_DIR MD.toml');
  OUT_DIR := PARAMSTR (1);
  LOAD_MD (PARAMSTR (2), 1, INFO);
  GEN_LIN;
  GEN_CIRC;
  GEN_CP;
END.
