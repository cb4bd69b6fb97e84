(*============================================================================*)
(* T35_MATH: the transcendental functions of the Pascal reference, in IEEE   *)
(* double arithmetic only, so that every x86-64 CPU gives the same bits.    *)
(*                                                                            *)
(* Why: FPC's SIN, COS, ARCTAN, ARCTAN2, TAN, LN, EXP compile to the x87     *)
(* instructions FSIN, FCOS, FPATAN, FPTAN, FYL2X, F2XM1 (or to RTL routines *)
(* built on them), whose extended results differ in the last bits between  *)
(* CPU vendors. The Rust core uses the `libm` crate (0.2.16), a pure-software *)
(* port of musl / FreeBSD msun. This unit ports the same routines, operation *)
(* for operation and in the same order, with every constant given as its   *)
(* IEEE-754 bit pattern (the hex words of the msun sources):                 *)
(*                                                                            *)
(*   libm src/math/     this unit                                             *)
(*   k_sin.rs           K_SIN                                                 *)
(*   k_cos.rs           K_COS                                                 *)
(*   k_tan.rs           K_TAN                                                 *)
(*   rem_pio2.rs        REM_PIO2 (the medium range; see below)               *)
(*   sin.rs, cos.rs     LM_SIN, LM_COS                                        *)
(*   sincos.rs          LM_SINCOS                                             *)
(*   tan.rs             LM_TAN                                                *)
(*   atan.rs            LM_ATAN                                               *)
(*   atan2.rs           LM_ATAN2                                              *)
(*   acos.rs            LM_ACOS (with its rational R)                         *)
(*   exp.rs             LM_EXP (with generic/scalbn.rs: LM_SCALBN)            *)
(*   log.rs             LM_LOG                                                *)
(*                                                                            *)
(* SQRT stays FPC's: IEEE 754 makes it correctly rounded (SQRTSD), as libm's *)
(* sqrt on x86-64 is the same instruction.                                    *)
(*                                                                            *)
(* Large arguments. rem_pio2.rs hands |x| >= 2^20*pi/2 (about 1.647e6 rad,  *)
(* high word >= $413921FB) to __rem_pio2_large. No argument of the reference *)
(* comes near it: every angle entering the kinematics is bounded by the     *)
(* input domain (code 14: |angle| <= 1e6 deg = 17453.3 rad, in and out of   *)
(* the coupling), and every other argument is a sum of a few such angles or  *)
(* of atan2 results (README.md, "Portable math", gives the proof per call    *)
(* site). So REM_PIO2 does not port __rem_pio2_large: an argument beyond the *)
(* medium range stops the program (runtime error 207) with a message, so a   *)
(* violation of the proof can never pass silently.                          *)
(*                                                                            *)
(* Differences from the Rust text that cannot change a result:              *)
(* - force_eval! (raising the inexact/underflow flags) is left out: flags   *)
(*   are not results;                                                         *)
(* - wrapping u32 tests such as (ix - $3FF00000) OR lx = 0 are written as    *)
(*   the equivalent comparisons, because the reference is built with        *)
(*   overflow checks (-Co).                                                   *)
(* Every float literal below is 0.5, 1, 1.5, 2, 3 or 4: exact in single, so  *)
(* FPC keeps the expression in double (SSE2); everything else is a bit       *)
(* pattern. make check-x87 proves the object has no x87 instruction.         *)
(*============================================================================*)
UNIT T35_MATH;

{$INLINE ON}
{$WRITEABLECONST OFF}

INTERFACE

FUNCTION LM_SIN (X :DOUBLE) :DOUBLE;
FUNCTION LM_COS (X :DOUBLE) :DOUBLE;
PROCEDURE LM_SINCOS (X :DOUBLE; VAR S, C :DOUBLE);
FUNCTION LM_TAN (X :DOUBLE) :DOUBLE;
FUNCTION LM_ATAN (X :DOUBLE) :DOUBLE;
FUNCTION LM_ATAN2 (Y, X :DOUBLE) :DOUBLE;
FUNCTION LM_ACOS (X :DOUBLE) :DOUBLE;
FUNCTION LM_EXP (X :DOUBLE) :DOUBLE;
FUNCTION LM_LOG (X :DOUBLE) :DOUBLE;
FUNCTION LM_SCALBN (X :DOUBLE; N :LONGINT) :DOUBLE;

(* The bits of a double and back (f64::to_bits, f64::from_bits).            *)
FUNCTION TO_BITS (X :DOUBLE) :QWORD; INLINE;
FUNCTION FROM_BITS (Q :QWORD) :DOUBLE; INLINE;

CONST
  (* Largest high word that REM_PIO2 reduces: |x| < 2^20*pi/2.              *)
  REM_PIO2_MEDIUM_HI = $413921FB;

IMPLEMENTATION

TYPE
  (* Q is signed because FPC reads a hex literal >= $8000000000000000 as   *)
  (* a negative INT64; U gives the same bits unsigned.                    *)
  TBITS = RECORD CASE INTEGER OF
    0: (D :DOUBLE);
    1: (Q :INT64);
    2: (U :QWORD);
  END;

FUNCTION TO_BITS (X :DOUBLE) :QWORD; INLINE;
VAR B :TBITS;
BEGIN
  B.D := X;
  TO_BITS := B.U;
END;

FUNCTION FROM_BITS (Q :QWORD) :DOUBLE; INLINE;
VAR B :TBITS;
BEGIN
  B.U := Q;
  FROM_BITS := B.D;
END;

(* (f64::to_bits(x) >> 32) as u32                                           *)
FUNCTION HI_WORD (X :DOUBLE) :LONGWORD; INLINE;
BEGIN
  HI_WORD := LONGWORD (TO_BITS (X) SHR 32);
END;

(* f64::to_bits(x) as u32                                                   *)
FUNCTION LO_WORD (X :DOUBLE) :LONGWORD; INLINE;
BEGIN
  LO_WORD := LONGWORD (TO_BITS (X) AND $FFFFFFFF);
END;

FUNCTION IS_NAN (X :DOUBLE) :BOOLEAN; INLINE;
BEGIN
  IS_NAN := (TO_BITS (X) AND QWORD ($7FFFFFFFFFFFFFFF)) > QWORD ($7FF0000000000000);
END;

(*--------------------------------------------------------------------------*)
(* k_sin.rs, k_cos.rs                                                       *)
(*--------------------------------------------------------------------------*)
CONST
  S1 :TBITS = (Q: $BFC5555555555549);   (* -1.66666666666666324348e-01 *)
  S2 :TBITS = (Q: $3F8111111110F8A6);   (*  8.33333333332248946124e-03 *)
  S3 :TBITS = (Q: $BF2A01A019C161D5);   (* -1.98412698298579493134e-04 *)
  S4 :TBITS = (Q: $3EC71DE357B1FE7D);   (*  2.75573137070700676789e-06 *)
  S5 :TBITS = (Q: $BE5AE5E68A2B9CEB);   (* -2.50507602534068634195e-08 *)
  S6 :TBITS = (Q: $3DE5D93A5ACFD57C);   (*  1.58969099521155010221e-10 *)

  C1 :TBITS = (Q: $3FA555555555554C);   (*  4.16666666666666019037e-02 *)
  C2 :TBITS = (Q: $BF56C16C16C15177);   (* -1.38888888888741095749e-03 *)
  C3 :TBITS = (Q: $3EFA01A019CB1590);   (*  2.48015872894767294178e-05 *)
  C4 :TBITS = (Q: $BE927E4F809C52AD);   (* -2.75573143513906633035e-07 *)
  C5 :TBITS = (Q: $3E21EE9EBDB4B1C4);   (*  2.08757232129817482790e-09 *)
  C6 :TBITS = (Q: $BDA8FAE9BE8838D4);   (* -1.13596475577881948265e-11 *)

FUNCTION K_SIN (X, Y :DOUBLE; IY :LONGINT) :DOUBLE;
VAR Z, W, R, V :DOUBLE;
BEGIN
  Z := X * X;
  W := Z * Z;
  R := S2.D + Z * (S3.D + Z * S4.D) + Z * W * (S5.D + Z * S6.D);
  V := Z * X;
  IF IY = 0 THEN
    K_SIN := X + V * (S1.D + Z * R)
  ELSE
    K_SIN := X - ((Z * (0.5 * Y - V * R) - Y) - V * S1.D);
END;

FUNCTION K_COS (X, Y :DOUBLE) :DOUBLE;
VAR Z, W, R, HZ :DOUBLE;
BEGIN
  Z := X * X;
  W := Z * Z;
  R := Z * (C1.D + Z * (C2.D + Z * C3.D)) + W * W * (C4.D + Z * (C5.D + Z * C6.D));
  HZ := 0.5 * Z;
  W := 1.0 - HZ;
  K_COS := W + (((1.0 - W) - HZ) + (Z * R - X * Y));
END;

(*--------------------------------------------------------------------------*)
(* k_tan.rs                                                                 *)
(*--------------------------------------------------------------------------*)
CONST
  T_COEF :ARRAY [0..12] OF TBITS = (
    (Q: $3FD5555555555563),   (*  3.33333333333334091986e-01 *)
    (Q: $3FC111111110FE7A),   (*  1.33333333333201242699e-01 *)
    (Q: $3FABA1BA1BB341FE),   (*  5.39682539762260521377e-02 *)
    (Q: $3F9664F48406D637),   (*  2.18694882948595424599e-02 *)
    (Q: $3F8226E3E96E8493),   (*  8.86323982359930005737e-03 *)
    (Q: $3F6D6D22C9560328),   (*  3.59207910759131235356e-03 *)
    (Q: $3F57DBC8FEE08315),   (*  1.45620945432529025516e-03 *)
    (Q: $3F4344D8F2F26501),   (*  5.88041240820264096874e-04 *)
    (Q: $3F3026F71A8D1068),   (*  2.46463134818469906812e-04 *)
    (Q: $3F147E88A03792A6),   (*  7.81794442939557092300e-05 *)
    (Q: $3F12B80F32F0A7E9),   (*  7.14072491382608190305e-05 *)
    (Q: $BEF375CBDB605373),   (* -1.85586374855275456654e-05 *)
    (Q: $3EFB2A7074BF7AD4));  (*  2.59073051863633712884e-05 *)
  PIO4    :TBITS = (Q: $3FE921FB54442D18);   (* 7.85398163397448278999e-01 *)
  PIO4_LO :TBITS = (Q: $3C81A62633145C07);   (* 3.06161699786838301793e-17 *)

(* f64::from_bits(f64::to_bits(x) & 0xFFFF_FFFF_0000_0000)                  *)
FUNCTION ZERO_LOW_WORD (X :DOUBLE) :DOUBLE; INLINE;
BEGIN
  ZERO_LOW_WORD := FROM_BITS (TO_BITS (X) AND QWORD ($FFFFFFFF00000000));
END;

FUNCTION K_TAN (X, Y :DOUBLE; ODD :LONGINT) :DOUBLE;
VAR HX :LONGWORD;
    BIG :BOOLEAN;
    Z, W, R, V, S, W0, A, A0 :DOUBLE;
BEGIN
  HX := HI_WORD (X);
  BIG := (HX AND $7FFFFFFF) >= $3FE59428;   (* |x| >= 0.6744 *)
  IF BIG THEN
    BEGIN
      IF (HX SHR 31) <> 0 THEN
        BEGIN
          X := -X;
          Y := -Y;
        END;
      X := (PIO4.D - X) + (PIO4_LO.D - Y);
      Y := 0.0;
    END;
  Z := X * X;
  W := Z * Z;
  R := T_COEF[1].D + W * (T_COEF[3].D + W * (T_COEF[5].D + W * (T_COEF[7].D
       + W * (T_COEF[9].D + W * T_COEF[11].D))));
  V := Z * (T_COEF[2].D + W * (T_COEF[4].D + W * (T_COEF[6].D + W * (T_COEF[8].D
       + W * (T_COEF[10].D + W * T_COEF[12].D)))));
  S := Z * X;
  R := Y + Z * (S * (R + V) + Y) + S * T_COEF[0].D;
  W := X + R;
  IF BIG THEN
    BEGIN
      S := 1.0 - 2.0 * ODD;
      V := S - 2.0 * (X + (R - W * W / (W + S)));
      IF (HX SHR 31) <> 0 THEN K_TAN := -V ELSE K_TAN := V;
      EXIT;
    END;
  IF ODD = 0 THEN
    BEGIN
      K_TAN := W;
      EXIT;
    END;
  (* -1.0/(x+r) has up to 2ulp error, so compute it accurately *)
  W0 := ZERO_LOW_WORD (W);
  V := R - (W0 - X);   (* w0+v = r+x *)
  A := -1.0 / W;
  A0 := ZERO_LOW_WORD (A);
  K_TAN := A0 + A * (1.0 + A0 * W0 + A0 * V);
END;

(*--------------------------------------------------------------------------*)
(* rem_pio2.rs: x = n*pi/2 + (y0 + y1), |y0 + y1| <= pi/4                   *)
(*--------------------------------------------------------------------------*)
CONST
  (* TO_INT = 1.5 / EPS = 1.5 * 2^52 *)
  TO_INT   :TBITS = (Q: $4338000000000000);
  INV_PIO2 :TBITS = (Q: $3FE45F306DC9C883);   (* 6.36619772367581382433e-01 *)
  PIO2_1   :TBITS = (Q: $3FF921FB54400000);   (* 1.57079632673412561417e+00 *)
  PIO2_1T  :TBITS = (Q: $3DD0B4611A626331);   (* 6.07710050650619224932e-11 *)
  PIO2_2   :TBITS = (Q: $3DD0B4611A600000);   (* 6.07710050630396597660e-11 *)
  PIO2_2T  :TBITS = (Q: $3BA3198A2E037073);   (* 2.02226624879595063154e-21 *)
  PIO2_3   :TBITS = (Q: $3BA3198A2E000000);   (* 2.02226624871116645580e-21 *)
  PIO2_3T  :TBITS = (Q: $397B839A252049C1);   (* 8.47842766036889956997e-32 *)

PROCEDURE BEYOND_MEDIUM (X :DOUBLE);
BEGIN
  WRITELN (STDERR, 'T35_MATH: REM_PIO2 reached |x| >= 2^20*pi/2 (x = ', X,
           '); the input domain (code 14) excludes such angles, so this is a bug');
  RUNERROR (207);
END;

PROCEDURE REM_PIO2_MEDIUM (X :DOUBLE; IX :LONGWORD; VAR N :LONGINT; VAR Y0, Y1 :DOUBLE);
VAR TMP, F_N, R, W, T :DOUBLE;
    EY, EX :LONGINT;
BEGIN
  (* rint(x/(pi/2)), Assume round-to-nearest. *)
  TMP := X * INV_PIO2.D + TO_INT.D;
  F_N := TMP - TO_INT.D;
  N := TRUNC (F_N);
  R := X - F_N * PIO2_1.D;
  W := F_N * PIO2_1T.D;   (* 1st round, good to 85 bits *)
  Y0 := R - W;
  EY := LONGINT ((TO_BITS (Y0) SHR 52) AND $7FF);
  EX := LONGINT (IX SHR 20);
  IF EX - EY > 16 THEN
    BEGIN
      (* 2nd round, good to 118 bits *)
      T := R;
      W := F_N * PIO2_2.D;
      R := T - W;
      W := F_N * PIO2_2T.D - ((T - R) - W);
      Y0 := R - W;
      EY := LONGINT ((TO_BITS (Y0) SHR 52) AND $7FF);
      IF EX - EY > 49 THEN
        BEGIN
          (* 3rd round, good to 151 bits, covers all cases *)
          T := R;
          W := F_N * PIO2_3.D;
          R := T - W;
          W := F_N * PIO2_3T.D - ((T - R) - W);
          Y0 := R - W;
        END;
    END;
  Y1 := (R - Y0) - W;
END;

(* x - k*pi/2 for the small multiples k = 1..4 (sign = 0) or -1..-4.       *)
PROCEDURE REM_PIO2_K (X :DOUBLE; K :LONGINT; VAR N :LONGINT; VAR Y0, Y1 :DOUBLE);
VAR Z :DOUBLE;
BEGIN
  IF K > 0 THEN
    BEGIN
      Z := X - K * PIO2_1.D;
      Y0 := Z - K * PIO2_1T.D;
      Y1 := (Z - Y0) - K * PIO2_1T.D;
    END
  ELSE
    BEGIN
      Z := X + (-K) * PIO2_1.D;
      Y0 := Z + (-K) * PIO2_1T.D;
      Y1 := (Z - Y0) + (-K) * PIO2_1T.D;
    END;
  N := K;
END;

PROCEDURE REM_PIO2 (X :DOUBLE; VAR N :LONGINT; VAR Y0, Y1 :DOUBLE);
VAR IX :LONGWORD;
    NEG :BOOLEAN;
BEGIN
  NEG := (TO_BITS (X) SHR 63) <> 0;
  IX := HI_WORD (X) AND $7FFFFFFF;
  IF IX <= $400F6A7A THEN                     (* |x| ~<= 5pi/4 *)
    BEGIN
      IF (IX AND $FFFFF) = $921FB THEN         (* |x| ~= pi/2 or 2pi/2 *)
        REM_PIO2_MEDIUM (X, IX, N, Y0, Y1)     (* cancellation -- use medium case *)
      ELSE IF IX <= $4002D97C THEN             (* |x| ~<= 3pi/4 *)
        BEGIN
          IF NEG THEN REM_PIO2_K (X, -1, N, Y0, Y1)
          ELSE REM_PIO2_K (X, 1, N, Y0, Y1);
        END
      ELSE IF NEG THEN REM_PIO2_K (X, -2, N, Y0, Y1)
      ELSE REM_PIO2_K (X, 2, N, Y0, Y1);
    END
  ELSE IF IX <= $401C463B THEN                (* |x| ~<= 9pi/4 *)
    BEGIN
      IF IX <= $4015FDBC THEN                  (* |x| ~<= 7pi/4 *)
        BEGIN
          IF IX = $4012D97C THEN               (* |x| ~= 3pi/2 *)
            REM_PIO2_MEDIUM (X, IX, N, Y0, Y1)
          ELSE IF NEG THEN REM_PIO2_K (X, -3, N, Y0, Y1)
          ELSE REM_PIO2_K (X, 3, N, Y0, Y1);
        END
      ELSE IF IX = $401921FB THEN              (* |x| ~= 4pi/2 *)
        REM_PIO2_MEDIUM (X, IX, N, Y0, Y1)
      ELSE IF NEG THEN REM_PIO2_K (X, -4, N, Y0, Y1)
      ELSE REM_PIO2_K (X, 4, N, Y0, Y1);
    END
  ELSE IF IX < REM_PIO2_MEDIUM_HI THEN        (* |x| ~< 2^20*(pi/2), medium size *)
    REM_PIO2_MEDIUM (X, IX, N, Y0, Y1)
  ELSE IF IX >= $7FF00000 THEN                (* x is inf or NaN *)
    BEGIN
      Y0 := X - X;
      Y1 := Y0;
      N := 0;
    END
  ELSE
    BEYOND_MEDIUM (X);
END;

(*--------------------------------------------------------------------------*)
(* sin.rs, cos.rs, sincos.rs, tan.rs                                         *)
(*--------------------------------------------------------------------------*)
FUNCTION LM_SIN (X :DOUBLE) :DOUBLE;
VAR IX :LONGWORD;
    N :LONGINT;
    Y0, Y1 :DOUBLE;
BEGIN
  IX := HI_WORD (X) AND $7FFFFFFF;
  IF IX <= $3FE921FB THEN                     (* |x| ~< pi/4 *)
    BEGIN
      IF IX < $3E500000 THEN LM_SIN := X      (* |x| < 2**-26 *)
      ELSE LM_SIN := K_SIN (X, 0.0, 0);
      EXIT;
    END;
  IF IX >= $7FF00000 THEN                     (* sin(Inf or NaN) is NaN *)
    BEGIN
      LM_SIN := X - X;
      EXIT;
    END;
  REM_PIO2 (X, N, Y0, Y1);
  CASE N AND 3 OF
    0: LM_SIN := K_SIN (Y0, Y1, 1);
    1: LM_SIN := K_COS (Y0, Y1);
    2: LM_SIN := -K_SIN (Y0, Y1, 1);
    ELSE LM_SIN := -K_COS (Y0, Y1);
  END;
END;

FUNCTION LM_COS (X :DOUBLE) :DOUBLE;
VAR IX :LONGWORD;
    N :LONGINT;
    Y0, Y1 :DOUBLE;
BEGIN
  IX := HI_WORD (X) AND $7FFFFFFF;
  IF IX <= $3FE921FB THEN                     (* |x| ~< pi/4 *)
    BEGIN
      (* x < 2**-27 * sqrt(2): x as i32 is 0 there, so the result is 1 *)
      IF (IX < $3E46A09E) AND (TRUNC (X) = 0) THEN LM_COS := 1.0
      ELSE LM_COS := K_COS (X, 0.0);
      EXIT;
    END;
  IF IX >= $7FF00000 THEN                     (* cos(Inf or NaN) is NaN *)
    BEGIN
      LM_COS := X - X;
      EXIT;
    END;
  REM_PIO2 (X, N, Y0, Y1);
  CASE N AND 3 OF
    0: LM_COS := K_COS (Y0, Y1);
    1: LM_COS := -K_SIN (Y0, Y1, 1);
    2: LM_COS := -K_COS (Y0, Y1);
    ELSE LM_COS := K_SIN (Y0, Y1, 1);
  END;
END;

PROCEDURE LM_SINCOS (X :DOUBLE; VAR S, C :DOUBLE);
VAR IX :LONGWORD;
    N :LONGINT;
    Y0, Y1, SS, CC :DOUBLE;
BEGIN
  IX := HI_WORD (X) AND $7FFFFFFF;
  IF IX <= $3FE921FB THEN                     (* |x| ~< pi/4 *)
    BEGIN
      IF IX < $3E46A09E THEN                   (* |x| < 2**-27 * sqrt(2) *)
        BEGIN
          S := X;
          C := 1.0;
        END
      ELSE
        BEGIN
          S := K_SIN (X, 0.0, 0);
          C := K_COS (X, 0.0);
        END;
      EXIT;
    END;
  IF IX >= $7FF00000 THEN                     (* sincos(Inf or NaN) is NaN *)
    BEGIN
      S := X - X;
      C := S;
      EXIT;
    END;
  REM_PIO2 (X, N, Y0, Y1);
  SS := K_SIN (Y0, Y1, 1);
  CC := K_COS (Y0, Y1);
  CASE N AND 3 OF
    0: BEGIN S := SS; C := CC; END;
    1: BEGIN S := CC; C := -SS; END;
    2: BEGIN S := -SS; C := -CC; END;
    ELSE BEGIN S := -CC; C := SS; END;
  END;
END;

FUNCTION LM_TAN (X :DOUBLE) :DOUBLE;
VAR IX :LONGWORD;
    N :LONGINT;
    Y0, Y1 :DOUBLE;
BEGIN
  IX := HI_WORD (X) AND $7FFFFFFF;
  IF IX <= $3FE921FB THEN                     (* |x| ~< pi/4 *)
    BEGIN
      IF IX < $3E400000 THEN LM_TAN := X      (* |x| < 2**-27 *)
      ELSE LM_TAN := K_TAN (X, 0.0, 0);
      EXIT;
    END;
  IF IX >= $7FF00000 THEN                     (* tan(Inf or NaN) is NaN *)
    BEGIN
      LM_TAN := X - X;
      EXIT;
    END;
  REM_PIO2 (X, N, Y0, Y1);
  LM_TAN := K_TAN (Y0, Y1, N AND 1);
END;

(*--------------------------------------------------------------------------*)
(* atan.rs                                                                  *)
(*--------------------------------------------------------------------------*)
CONST
  ATANHI :ARRAY [0..3] OF TBITS = (
    (Q: $3FDDAC670561BB4F),   (* atan(0.5)hi 4.63647609000806093515e-01 *)
    (Q: $3FE921FB54442D18),   (* atan(1.0)hi 7.85398163397448278999e-01 *)
    (Q: $3FEF730BD281F69B),   (* atan(1.5)hi 9.82793723247329054082e-01 *)
    (Q: $3FF921FB54442D18));  (* atan(inf)hi 1.57079632679489655800e+00 *)
  ATANLO :ARRAY [0..3] OF TBITS = (
    (Q: $3C7A2B7F222F65E2),   (* atan(0.5)lo 2.26987774529616870924e-17 *)
    (Q: $3C81A62633145C07),   (* atan(1.0)lo 3.06161699786838301793e-17 *)
    (Q: $3C7007887AF0CBBD),   (* atan(1.5)lo 1.39033110312309984516e-17 *)
    (Q: $3C91A62633145C07));  (* atan(inf)lo 6.12323399573676603587e-17 *)
  AT :ARRAY [0..10] OF TBITS = (
    (Q: $3FD555555555550D),   (*  3.33333333333329318027e-01 *)
    (Q: $BFC999999998EBC4),   (* -1.99999999998764832476e-01 *)
    (Q: $3FC24924920083FF),   (*  1.42857142725034663711e-01 *)
    (Q: $BFBC71C6FE231671),   (* -1.11111104054623557880e-01 *)
    (Q: $3FB745CDC54C206E),   (*  9.09088713343650656196e-02 *)
    (Q: $BFB3B0F2AF749A6D),   (* -7.69187620504482999495e-02 *)
    (Q: $3FB10D66A0D03D51),   (*  6.66107313738753120669e-02 *)
    (Q: $BFADDE2D52DEFD9A),   (* -5.83357013379057348645e-02 *)
    (Q: $3FA97B4B24760DEB),   (*  4.97687799461593236017e-02 *)
    (Q: $BFA2B4442C6A6C2F),   (* -3.65315727442169155270e-02 *)
    (Q: $3F90AD3AE322DA11));  (*  1.62858201153657823623e-02 *)
  (* atan.rs adds f64::from_bits(0x0380_0000) (meant as 0x1p-120f, a tiny  *)
  (* subnormal as written) to atan(inf)hi; the sum is atan(inf)hi.         *)
  ATAN_TINY :TBITS = (Q: $0000000003800000);

FUNCTION LM_ATAN (X :DOUBLE) :DOUBLE;
VAR IX :LONGWORD;
    NEG :BOOLEAN;
    ID :LONGINT;
    Z, W, S1_, S2_ :DOUBLE;
BEGIN
  IX := HI_WORD (X);
  NEG := (IX SHR 31) <> 0;
  IX := IX AND $7FFFFFFF;
  IF IX >= $44100000 THEN                     (* |x| >= 2^66 *)
    BEGIN
      IF IS_NAN (X) THEN
        LM_ATAN := X
      ELSE
        BEGIN
          Z := ATANHI[3].D + ATAN_TINY.D;
          IF NEG THEN LM_ATAN := -Z ELSE LM_ATAN := Z;
        END;
      EXIT;
    END;
  IF IX < $3FDC0000 THEN                      (* |x| < 0.4375 *)
    BEGIN
      IF IX < $3E400000 THEN                   (* |x| < 2^-27 *)
        BEGIN
          LM_ATAN := X;
          EXIT;
        END;
      ID := -1;
    END
  ELSE
    BEGIN
      X := ABS (X);
      IF IX < $3FF30000 THEN                   (* |x| < 1.1875 *)
        BEGIN
          IF IX < $3FE60000 THEN               (* 7/16 <= |x| < 11/16 *)
            BEGIN
              X := (2.0 * X - 1.0) / (2.0 + X);
              ID := 0;
            END
          ELSE                                 (* 11/16 <= |x| < 19/16 *)
            BEGIN
              X := (X - 1.0) / (X + 1.0);
              ID := 1;
            END;
        END
      ELSE IF IX < $40038000 THEN              (* |x| < 2.4375 *)
        BEGIN
          X := (X - 1.5) / (1.0 + 1.5 * X);
          ID := 2;
        END
      ELSE                                     (* 2.4375 <= |x| < 2^66 *)
        BEGIN
          X := -1.0 / X;
          ID := 3;
        END;
    END;
  Z := X * X;
  W := Z * Z;
  (* break sum from i=0 to 10 AT[i]z**(i+1) into odd and even poly *)
  S1_ := Z * (AT[0].D + W * (AT[2].D + W * (AT[4].D + W * (AT[6].D + W * (AT[8].D
         + W * AT[10].D)))));
  S2_ := W * (AT[1].D + W * (AT[3].D + W * (AT[5].D + W * (AT[7].D + W * AT[9].D))));
  IF ID < 0 THEN
    BEGIN
      LM_ATAN := X - X * (S1_ + S2_);
      EXIT;
    END;
  Z := ATANHI[ID].D - (X * (S1_ + S2_) - ATANLO[ID].D - X);
  IF NEG THEN LM_ATAN := -Z ELSE LM_ATAN := Z;
END;

(*--------------------------------------------------------------------------*)
(* atan2.rs                                                                 *)
(*--------------------------------------------------------------------------*)
CONST
  PI_B    :TBITS = (Q: $400921FB54442D18);   (* 3.1415926535897931160E+00 *)
  PI_LO_B :TBITS = (Q: $3CA1A62633145C07);   (* 1.2246467991473531772E-16 *)

FUNCTION LM_ATAN2 (Y, X :DOUBLE) :DOUBLE;
VAR IX, LX, IY, LY, M :LONGWORD;
    Z :DOUBLE;
BEGIN
  IF IS_NAN (X) OR IS_NAN (Y) THEN
    BEGIN
      LM_ATAN2 := X + Y;
      EXIT;
    END;
  IX := HI_WORD (X);
  LX := LO_WORD (X);
  IY := HI_WORD (Y);
  LY := LO_WORD (Y);
  IF (IX = $3FF00000) AND (LX = 0) THEN       (* x = 1.0 *)
    BEGIN
      LM_ATAN2 := LM_ATAN (Y);
      EXIT;
    END;
  M := ((IY SHR 31) AND 1) OR ((IX SHR 30) AND 2);   (* 2*sign(x)+sign(y) *)
  IX := IX AND $7FFFFFFF;
  IY := IY AND $7FFFFFFF;

  (* when y = 0 *)
  IF (IY OR LY) = 0 THEN
    BEGIN
      CASE M OF
        0, 1: LM_ATAN2 := Y;                 (* atan(+-0,+anything)=+-0 *)
        2:    LM_ATAN2 := PI_B.D;            (* atan(+0,-anything) = PI *)
        ELSE  LM_ATAN2 := -PI_B.D;           (* atan(-0,-anything) =-PI *)
      END;
      EXIT;
    END;
  (* when x = 0 *)
  IF (IX OR LX) = 0 THEN
    BEGIN
      IF (M AND 1) <> 0 THEN LM_ATAN2 := -PI_B.D / 2.0 ELSE LM_ATAN2 := PI_B.D / 2.0;
      EXIT;
    END;
  (* when x is INF *)
  IF IX = $7FF00000 THEN
    BEGIN
      IF IY = $7FF00000 THEN
        CASE M OF
          0:   LM_ATAN2 := PI_B.D / 4.0;             (* atan(+INF,+INF) *)
          1:   LM_ATAN2 := -PI_B.D / 4.0;            (* atan(-INF,+INF) *)
          2:   LM_ATAN2 := 3.0 * PI_B.D / 4.0;       (* atan(+INF,-INF) *)
          ELSE LM_ATAN2 := -3.0 * PI_B.D / 4.0;      (* atan(-INF,-INF) *)
        END
      ELSE
        CASE M OF
          0:   LM_ATAN2 := 0.0;                      (* atan(+...,+INF) *)
          1:   LM_ATAN2 := -0.0;                     (* atan(-...,+INF) *)
          2:   LM_ATAN2 := PI_B.D;                   (* atan(+...,-INF) *)
          ELSE LM_ATAN2 := -PI_B.D;                  (* atan(-...,-INF) *)
        END;
      EXIT;
    END;
  (* |y/x| > 0x1p64 (ix + 64 << 20 cannot wrap: ix <= $7FEFFFFF here) *)
  IF (IX + (64 SHL 20) < IY) OR (IY = $7FF00000) THEN
    BEGIN
      IF (M AND 1) <> 0 THEN LM_ATAN2 := -PI_B.D / 2.0 ELSE LM_ATAN2 := PI_B.D / 2.0;
      EXIT;
    END;
  (* z = atan(|y/x|) without spurious underflow *)
  IF ((M AND 2) <> 0) AND (IY + (64 SHL 20) < IX) THEN   (* |y/x| < 0x1p-64, x<0 *)
    Z := 0.0
  ELSE
    Z := LM_ATAN (ABS (Y / X));
  CASE M OF
    0:   LM_ATAN2 := Z;                              (* atan(+,+) *)
    1:   LM_ATAN2 := -Z;                             (* atan(-,+) *)
    2:   LM_ATAN2 := PI_B.D - (Z - PI_LO_B.D);       (* atan(+,-) *)
    ELSE LM_ATAN2 := (Z - PI_LO_B.D) - PI_B.D;       (* atan(-,-) *)
  END;
END;

(*--------------------------------------------------------------------------*)
(* acos.rs                                                                  *)
(*--------------------------------------------------------------------------*)
CONST
  PIO2_HI :TBITS = (Q: $3FF921FB54442D18);   (* 1.57079632679489655800e+00 *)
  PIO2_LO :TBITS = (Q: $3C91A62633145C07);   (* 6.12323399573676603587e-17 *)
  PS0 :TBITS = (Q: $3FC5555555555555);       (*  1.66666666666666657415e-01 *)
  PS1 :TBITS = (Q: $BFD4D61203EB6F7D);       (* -3.25565818622400915405e-01 *)
  PS2 :TBITS = (Q: $3FC9C1550E884455);       (*  2.01212532134862925881e-01 *)
  PS3 :TBITS = (Q: $BFA48228B5688F3B);       (* -4.00555345006794114027e-02 *)
  PS4 :TBITS = (Q: $3F49EFE07501B288);       (*  7.91534994289814532176e-04 *)
  PS5 :TBITS = (Q: $3F023DE10DFDF709);       (*  3.47933107596021167570e-05 *)
  QS1 :TBITS = (Q: $C0033A271C8A2D4B);       (* -2.40339491173441421878e+00 *)
  QS2 :TBITS = (Q: $40002AE59C598AC8);       (*  2.02094576023350569471e+00 *)
  QS3 :TBITS = (Q: $BFE6066C1B8D0159);       (* -6.88283971605453293030e-01 *)
  QS4 :TBITS = (Q: $3FB3B8C5B12E9282);       (*  7.70381505559019352791e-02 *)
  X1P_120 :TBITS = (Q: $3870000000000000);   (* 2^-120 *)

FUNCTION ACOS_R (Z :DOUBLE) :DOUBLE;
VAR P, Q :DOUBLE;
BEGIN
  P := Z * (PS0.D + Z * (PS1.D + Z * (PS2.D + Z * (PS3.D + Z * (PS4.D + Z * PS5.D)))));
  Q := 1.0 + Z * (QS1.D + Z * (QS2.D + Z * (QS3.D + Z * QS4.D)));
  ACOS_R := P / Q;
END;

FUNCTION LM_ACOS (X :DOUBLE) :DOUBLE;
VAR HX, IX, LX :LONGWORD;
    Z, W, S, C, DF :DOUBLE;
BEGIN
  HX := HI_WORD (X);
  IX := HX AND $7FFFFFFF;
  (* |x| >= 1 or nan *)
  IF IX >= $3FF00000 THEN
    BEGIN
      LX := LO_WORD (X);
      IF (IX = $3FF00000) AND (LX = 0) THEN
        BEGIN
          (* acos(1)=0, acos(-1)=pi *)
          IF (HX SHR 31) <> 0 THEN LM_ACOS := 2.0 * PIO2_HI.D + X1P_120.D
          ELSE LM_ACOS := 0.0;
        END
      ELSE
        LM_ACOS := 0.0 / (X - X);
      EXIT;
    END;
  (* |x| < 0.5 *)
  IF IX < $3FE00000 THEN
    BEGIN
      IF IX <= $3C600000 THEN                  (* |x| < 2**-57 *)
        LM_ACOS := PIO2_HI.D + X1P_120.D
      ELSE
        LM_ACOS := PIO2_HI.D - (X - (PIO2_LO.D - X * ACOS_R (X * X)));
      EXIT;
    END;
  (* x < -0.5 *)
  IF (HX SHR 31) <> 0 THEN
    BEGIN
      Z := (1.0 + X) * 0.5;
      S := SQRT (Z);
      W := ACOS_R (Z) * S - PIO2_LO.D;
      LM_ACOS := 2.0 * (PIO2_HI.D - (S + W));
      EXIT;
    END;
  (* x > 0.5 *)
  Z := (1.0 - X) * 0.5;
  S := SQRT (Z);
  DF := ZERO_LOW_WORD (S);
  C := (Z - DF * DF) / (S + DF);
  W := ACOS_R (Z) * S + C;
  LM_ACOS := 2.0 * (DF + W);
END;

(*--------------------------------------------------------------------------*)
(* generic/scalbn.rs for f64: x * 2^n                                        *)
(*--------------------------------------------------------------------------*)
CONST
  X1P1023   :TBITS = (Q: $7FE0000000000000);  (* 2^1023 = f_exp_max *)
  X1P_1022  :TBITS = (Q: $0010000000000000);  (* 2^-1022 = f_exp_min *)
  X1P53     :TBITS = (Q: $4340000000000000);  (* 2^53 = f_pow_subnorm *)
  EXP_MAX   = 1023;
  EXP_MIN   = -1022;
  SUBNORM_ADD = 969;                          (* -exp_min - 53 *)

FUNCTION LM_SCALBN (X :DOUBLE; N :LONGINT) :DOUBLE;
VAR MUL :DOUBLE;
BEGIN
  IF N > EXP_MAX THEN
    BEGIN
      X := X * X1P1023.D;
      N := N - EXP_MAX;
      IF N > EXP_MAX THEN
        BEGIN
          X := X * X1P1023.D;
          N := N - EXP_MAX;
          IF N > EXP_MAX THEN N := EXP_MAX;
        END;
    END
  ELSE IF N < EXP_MIN THEN
    BEGIN
      MUL := X1P_1022.D * X1P53.D;
      X := X * MUL;
      N := N + SUBNORM_ADD;
      IF N < EXP_MIN THEN
        BEGIN
          X := X * MUL;
          N := N + SUBNORM_ADD;
          IF N < EXP_MIN THEN N := EXP_MIN;
        END;
    END;
  LM_SCALBN := X * FROM_BITS (QWORD (1023 + N) SHL 52);
END;

(*--------------------------------------------------------------------------*)
(* exp.rs                                                                   *)
(*--------------------------------------------------------------------------*)
CONST
  HALF_PM :ARRAY [0..1] OF TBITS = ((Q: $3FE0000000000000), (Q: $BFE0000000000000));
  LN2HI  :TBITS = (Q: $3FE62E42FEE00000);    (* 6.93147180369123816490e-01 *)
  LN2LO  :TBITS = (Q: $3DEA39EF35793C76);    (* 1.90821492927058770002e-10 *)
  INVLN2 :TBITS = (Q: $3FF71547652B82FE);    (* 1.44269504088896338700e+00 *)
  P1 :TBITS = (Q: $3FC555555555553E);        (*  1.66666666666666019037e-01 *)
  P2 :TBITS = (Q: $BF66C16C16BEBD93);        (* -2.77777777770155933842e-03 *)
  P3 :TBITS = (Q: $3F11566AAF25DE2C);        (*  6.61375632143793436117e-05 *)
  P4 :TBITS = (Q: $BEBBBD41C5D26BF1);        (* -1.65339022054652515390e-06 *)
  P5 :TBITS = (Q: $3E66376972BEA4D0);        (*  4.13813679705723846039e-08 *)
  EXP_OVER  :TBITS = (Q: $40862E42FEFA39EF); (*  709.782712893383973096 *)
  EXP_UNDER :TBITS = (Q: $C086232BDD7ABCD2); (* -708.39641853226410622 *)
  EXP_ZERO  :TBITS = (Q: $C0874910D52D3051); (* -745.13321910194110842 *)

FUNCTION LM_EXP (X :DOUBLE) :DOUBLE;
VAR HX :LONGWORD;
    SIGN, K :LONGINT;
    HI, LO, C, XX, Y :DOUBLE;
BEGIN
  HX := HI_WORD (X);
  SIGN := LONGINT (HX SHR 31);
  HX := HX AND $7FFFFFFF;                     (* high word of |x| *)

  (* special cases *)
  IF HX >= $4086232B THEN                     (* if |x| >= 708.39... *)
    BEGIN
      IF IS_NAN (X) THEN
        BEGIN
          LM_EXP := X;
          EXIT;
        END;
      IF X > EXP_OVER.D THEN                   (* overflow if x!=inf *)
        BEGIN
          LM_EXP := X * X1P1023.D;
          EXIT;
        END;
      IF X < EXP_UNDER.D THEN                  (* underflow if x!=-inf *)
        IF X < EXP_ZERO.D THEN
          BEGIN
            LM_EXP := 0.0;
            EXIT;
          END;
    END;

  (* argument reduction *)
  IF HX > $3FD62E42 THEN                      (* if |x| > 0.5 ln2 *)
    BEGIN
      IF HX >= $3FF0A2B2 THEN                  (* if |x| >= 1.5 ln2 *)
        K := TRUNC (INVLN2.D * X + HALF_PM[SIGN].D)
      ELSE
        K := 1 - SIGN - SIGN;
      HI := X - K * LN2HI.D;                   (* k*ln2hi is exact here *)
      LO := K * LN2LO.D;
      X := HI - LO;
    END
  ELSE IF HX > $3E300000 THEN                 (* if |x| > 2**-28 *)
    BEGIN
      K := 0;
      HI := X;
      LO := 0.0;
    END
  ELSE
    BEGIN
      LM_EXP := 1.0 + X;                       (* inexact if x!=0 *)
      EXIT;
    END;

  (* x is now in primary range *)
  XX := X * X;
  C := X - XX * (P1.D + XX * (P2.D + XX * (P3.D + XX * (P4.D + XX * P5.D))));
  Y := 1.0 + (X * C / (2.0 - C) - LO + HI);
  IF K = 0 THEN LM_EXP := Y ELSE LM_EXP := LM_SCALBN (Y, K);
END;

(*--------------------------------------------------------------------------*)
(* log.rs                                                                   *)
(*--------------------------------------------------------------------------*)
CONST
  LN2_HI :TBITS = (Q: $3FE62E42FEE00000);    (* 6.93147180369123816490e-01 *)
  LN2_LO :TBITS = (Q: $3DEA39EF35793C76);    (* 1.90821492927058770002e-10 *)
  LG1 :TBITS = (Q: $3FE5555555555593);       (* 6.666666666666735130e-01 *)
  LG2 :TBITS = (Q: $3FD999999997FA04);       (* 3.999999999940941908e-01 *)
  LG3 :TBITS = (Q: $3FD2492494229359);       (* 2.857142874366239149e-01 *)
  LG4 :TBITS = (Q: $3FCC71C51D8E78AF);       (* 2.222219843214978396e-01 *)
  LG5 :TBITS = (Q: $3FC7466496CB03DE);       (* 1.818357216161805012e-01 *)
  LG6 :TBITS = (Q: $3FC39A09D078C69F);       (* 1.531383769920937332e-01 *)
  LG7 :TBITS = (Q: $3FC2F112DF3E5244);       (* 1.479819860511658591e-01 *)
  X1P54 :TBITS = (Q: $4350000000000000);     (* 2^54 *)

FUNCTION LM_LOG (X :DOUBLE) :DOUBLE;
VAR UI :QWORD;
    HX :LONGWORD;
    K :LONGINT;
    F, HFSQ, S, Z, W, T1, T2, R, DK :DOUBLE;
BEGIN
  UI := TO_BITS (X);
  HX := LONGWORD (UI SHR 32);
  K := 0;
  IF (HX < $00100000) OR ((HX SHR 31) <> 0) THEN
    BEGIN
      IF (UI SHL 1) = 0 THEN
        BEGIN
          LM_LOG := -1.0 / (X * X);            (* log(+-0)=-inf *)
          EXIT;
        END;
      IF (HX SHR 31) <> 0 THEN
        BEGIN
          LM_LOG := (X - X) / 0.0;             (* log(-#) = NaN *)
          EXIT;
        END;
      (* subnormal number, scale x up *)
      K := K - 54;
      X := X * X1P54.D;
      UI := TO_BITS (X);
      HX := LONGWORD (UI SHR 32);
    END
  ELSE IF HX >= $7FF00000 THEN
    BEGIN
      LM_LOG := X;
      EXIT;
    END
  ELSE IF (HX = $3FF00000) AND ((UI SHL 32) = 0) THEN
    BEGIN
      LM_LOG := 0.0;
      EXIT;
    END;

  (* reduce x into [sqrt(2)/2, sqrt(2)] *)
  HX := HX + ($3FF00000 - $3FE6A09E);
  K := K + LONGINT (HX SHR 20) - $3FF;
  HX := (HX AND $000FFFFF) + $3FE6A09E;
  UI := (QWORD (HX) SHL 32) OR (UI AND $FFFFFFFF);
  X := FROM_BITS (UI);

  F := X - 1.0;
  HFSQ := 0.5 * F * F;
  S := F / (2.0 + F);
  Z := S * S;
  W := Z * Z;
  T1 := W * (LG2.D + W * (LG4.D + W * LG6.D));
  T2 := Z * (LG1.D + W * (LG3.D + W * (LG5.D + W * LG7.D)));
  R := T2 + T1;
  DK := K;
  LM_LOG := S * (HFSQ + R) + DK * LN2_LO.D - HFSQ + F + DK * LN2_HI.D;
END;

END.
