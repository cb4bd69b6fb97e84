(*============================================================================*)
(* T35_BERN: certified isolation of the real roots of a degree-12 polynomial  *)
(* in Bernstein form on [-1, 1], the port of crates/rho3-t35/src/ik/          *)
(* bernstein.rs, operation for operation (README.md, "Every solution").       *)
(*                                                                            *)
(* The polynomial comes from 13 values at Chebyshev nodes (an exact           *)
(* interpolation) with a bound on their errors. Descartes' rule of signs in   *)
(* the Bernstein basis decides an interval: no sign change in the             *)
(* coefficients means no root, exactly one means exactly one root. A          *)
(* coefficient within the error bound has no certain sign; an interval that   *)
(* cannot be decided is halved by de Casteljau's algorithm (convex            *)
(* combinations: the error bound carries over unchanged). What remains        *)
(* undecided is reported as such, never dropped: ART_OFFEN (every coefficient *)
(* within the bound: the caller resamples) or ART_HAUFEN (narrower than       *)
(* MIN_WIDTH and still sign changes: roots closer than the data separate).    *)
(*                                                                            *)
(* The constant matrices are t35_bernstein.inc, generated with the Rust ones  *)
(* by crates/rho3-t35/src/ik/bernstein_matrix.py as IEEE bit patterns.        *)
(* Arrays of coefficients are indexed 0..12 as in Rust (the index is the      *)
(* Bernstein degree).                                                         *)
(*============================================================================*)
UNIT T35_BERN;

INTERFACE

USES T35;

CONST
  BERN_GRAD    = 12;     (* DEG: degree of the polynomials                    *)
  MAX_STUECKE  = 24;     (* MAX_PIECES: most intervals one isolation reports  *)
  BERN_TIEFE   = 41;     (* MAX_DEPTH: deepest halving, log2(2/MIN_WIDTH)     *)
  MAX_TEILUNGEN = 2048;  (* MAX_SPLITS: most halvings of one isolation; one   *)
                         (* more is an overflow (the caller's code 6)         *)
  REFINE_ITER  = 60;     (* steps of BERN_REFINE (safeguarded Newton; 60 also *)
                         (* covers bisection to the resolution of [0, 1])     *)

{$WRITEABLECONST OFF}
CONST
  MIN_WIDTH    :REAL = 9.094947017729282E-13;   (* 2^-40: narrowest interval *)
                                                (* that is still halved      *)
  EPSILON_D    :REAL = 2.220446049250313E-16;   (* f64::EPSILON = 2^-52      *)
  MIN_POS_D    :REAL = 2.2250738585072014E-308; (* f64::MIN_POSITIVE         *)
{$WRITEABLECONST ON}

TYPE
  TBERN        = ARRAY [0..BERN_GRAD] OF REAL;         (* Bern                 *)
  TBERN_MATRIX = ARRAY [0..BERN_GRAD, 0..BERN_GRAD] OF REAL;
  (* The generated constants: bit patterns, read through the REAL variant.  *)
  TBITS_BERN   = RECORD CASE BOOLEAN OF
                   FALSE : (Q :ARRAY [0..BERN_GRAD] OF INT64);
                   TRUE  : (D :TBERN);
                 END;
  TBITS_MATRIX = RECORD CASE BOOLEAN OF
                   FALSE : (Q :ARRAY [0..BERN_GRAD, 0..BERN_GRAD] OF INT64);
                   TRUE  : (D :TBERN_MATRIX);
                 END;
  TBITS_GLOBAL = RECORD CASE BOOLEAN OF
                   FALSE : (Q :ARRAY [0..1, 0..BERN_GRAD, 0..BERN_GRAD] OF INT64);
                   TRUE  : (D :ARRAY [0..1] OF TBERN_MATRIX);
                 END;
  TBITS_HALB   = RECORD CASE BOOLEAN OF
                   FALSE : (Q :ARRAY [0..BERN_GRAD, 0..1] OF INT64);
                   TRUE  : (D :ARRAY [0..BERN_GRAD, 0..1] OF REAL);
                 END;

  (* Kind: what is known of the roots in an interval                        *)
  TART = (ART_EINE,        (* One: exactly one simple root                  *)
          ART_HAUFEN,      (* Cluster: sign changes left, narrower than     *)
                           (* MIN_WIDTH                                     *)
          ART_OFFEN);      (* Undecided: every coefficient within the bound *)
  TSTUECK = RECORD         (* Piece                                         *)
    LO, HI :REAL;          (* THE INTERVAL OF [-1, 1]                       *)
    ART :TART;
    WURZEL :REAL;          (* ART_EINE: THE ROOT (BERN_REFINE), ELSE THE    *)
                           (* MIDDLE                                        *)
  END;
  TSTUECKE = RECORD        (* Pieces                                        *)
    LISTE :ARRAY [1..MAX_STUECKE] OF TSTUECK;  (* ASCENDING                 *)
    LEN :INTEGER;
    UEBERLAUF :BOOLEAN;    (* MORE THAN MAX_STUECKE NEEDED (NEVER SEEN)      *)
    TEILUNGEN :LONGINT;    (* DE CASTELJAU HALVINGS DONE                    *)
    ABBRUCH :BOOLEAN;      (* MAX_TEILUNGEN REACHED: THE ISOLATION STOPPED   *)
  END;

{$I t35_bernstein.inc}

(* bernstein.rs apply: coefficients M*V of values V with errors ERR, and    *)
(* the coefficients' error bound                                            *)
PROCEDURE BERN_APPLY (CONST M :TBERN_MATRIX; CONST V, ERR :TBERN;
                      VAR B :TBERN; VAR BOUND :REAL);
(* bernstein.rs from_values: values at NODES -> coefficients on [-1, 1]      *)
PROCEDURE BERN_FROM_VALUES (CONST V, ERR :TBERN; VAR B :TBERN; VAR BOUND :REAL);
(* bernstein.rs split: de Casteljau at the midpoint                         *)
PROCEDURE BERN_SPLIT (CONST B :TBERN; VAR LINKS, RECHTS :TBERN);
(* bernstein.rs eval: the polynomial at X in [0, 1] of its interval         *)
FUNCTION BERN_EVAL (CONST B :TBERN; X :REAL) :REAL;
(* bernstein.rs pow12: X^12 by four multiplications                         *)
FUNCTION POW12 (X :REAL) :REAL;
(* bernstein.rs isolate: the roots of B (each coefficient within BOUND)      *)
PROCEDURE BERN_ISOLATE (CONST B :TBERN; BOUND :REAL; VAR P :TSTUECKE);
(* bernstein.rs refine: the root of C in its interval, as a fraction of it   *)
FUNCTION BERN_REFINE (CONST C :TBERN; BOUND :REAL) :REAL;
(* FPC reads a real literal into EXTENDED and rounds it again to DOUBLE, so  *)
(* a decimal typed constant is not guaranteed to be the double of Rust's     *)
(* correctly rounded literal. Every unit of the port checks its typed       *)
(* constants at initialization against the IEEE bits of the Rust values     *)
(* (computed with Python's float()) and stops the program (exit code 3) on  *)
(* a difference.                                                            *)
PROCEDURE KONSTANTE_PRUEFEN (CONST NAME :STRING; X :REAL; BITS :INT64);

IMPLEMENTATION

{$WRITEABLECONST OFF}
CONST
  (* 2.0 * NCOEF * f64::EPSILON of bernstein.rs apply: 13 roundings per      *)
  (* coefficient, twice                                                      *)
  APPLY_ULPS :REAL = 5.773159728050814E-15;
  (* Binomial coefficients C(12, I) and C(11, I)                             *)
  BINOM12 :ARRAY [0..12] OF REAL =
    (1.0, 12.0, 66.0, 220.0, 495.0, 792.0, 924.0, 792.0, 495.0, 220.0, 66.0, 12.0, 1.0);
  BINOM11 :ARRAY [0..11] OF REAL =
    (1.0, 11.0, 55.0, 165.0, 330.0, 462.0, 462.0, 330.0, 165.0, 55.0, 11.0, 1.0);
{$WRITEABLECONST ON}

TYPE
  TABL = ARRAY [0..BERN_GRAD - 1] OF REAL;     (* degree-11 derivative      *)

PROCEDURE BERN_APPLY (CONST M :TBERN_MATRIX; CONST V, ERR :TBERN;
                      VAR B :TBERN; VAR BOUND :REAL);
VAR I, J :INTEGER;
    S, E, A :REAL;
BEGIN
  BOUND := 0.0;
  FOR I := 0 TO BERN_GRAD DO
  BEGIN
    S := 0.0; E := 0.0; A := 0.0;
    FOR J := 0 TO BERN_GRAD DO
    BEGIN
      S := S + M[I, J]*V[J];
      E := E + ABS (M[I, J])*ERR[J];
      A := A + ABS (M[I, J]*V[J]);
    END;
    B[I] := S;
    (* THE PRODUCT ITSELF ROUNDS AT MOST 13 TIMES PER COEFFICIENT *)
    BOUND := FMAX_R (BOUND, E + APPLY_ULPS*A);
  END;
END;

PROCEDURE BERN_FROM_VALUES (CONST V, ERR :TBERN; VAR B :TBERN; VAR BOUND :REAL);
BEGIN
  BERN_APPLY (VAL_TO_BERN_BITS.D, V, ERR, B, BOUND);
END;

PROCEDURE BERN_SPLIT (CONST B :TBERN; VAR LINKS, RECHTS :TBERN);
VAR W :TBERN;
    R, I :INTEGER;
BEGIN
  W := B;
  LINKS[0] := W[0];
  RECHTS[BERN_GRAD] := W[BERN_GRAD];
  FOR R := 1 TO BERN_GRAD DO
  BEGIN
    FOR I := 0 TO BERN_GRAD - R DO
      W[I] := 0.5*(W[I] + W[I + 1]);
    LINKS[R] := W[0];
    RECHTS[BERN_GRAD - R] := W[BERN_GRAD - R];
  END;
END;

FUNCTION POW12 (X :REAL) :REAL;
VAR X2, X4 :REAL;
BEGIN
  X2 := X*X;
  X4 := X2*X2;
  POW12 := X4*X4*X4;
END;

(* Horner's scheme in X/(1-X) or (1-X)/X, whichever is at most 1            *)
FUNCTION BERN_EVAL (CONST B :TBERN; X :REAL) :REAL;
VAR Y, S :REAL;
    I :INTEGER;
BEGIN
  IF X <= 0.5
  THEN
    BEGIN
      Y := X/(1.0 - X);
      S := B[BERN_GRAD]*BINOM12[BERN_GRAD];
      FOR I := BERN_GRAD - 1 DOWNTO 0 DO
        S := S*Y + B[I]*BINOM12[I];
      BERN_EVAL := S*POW12 (1.0 - X);
    END
  ELSE
    BEGIN
      Y := (1.0 - X)/X;
      S := B[0]*BINOM12[0];
      FOR I := 1 TO BERN_GRAD DO
        S := S*Y + B[I]*BINOM12[I];
      BERN_EVAL := S*POW12 (X);
    END;
END;

(* A degree-11 Bernstein polynomial at X in [0, 1] (the derivative in       *)
(* BERN_REFINE)                                                             *)
FUNCTION EVAL11 (CONST D :TABL; X :REAL) :REAL;
VAR Y, S :REAL;
    I :INTEGER;
BEGIN
  IF X <= 0.5
  THEN
    BEGIN
      Y := X/(1.0 - X);
      S := D[11]*BINOM11[11];
      FOR I := 10 DOWNTO 0 DO
        S := S*Y + D[I]*BINOM11[I];
      EVAL11 := S*POW12 (1.0 - X)/(1.0 - X);
    END
  ELSE
    BEGIN
      Y := (1.0 - X)/X;
      S := D[0]*BINOM11[0];
      FOR I := 1 TO 11 DO
        S := S*Y + D[I]*BINOM11[I];
      EVAL11 := S*POW12 (X)/X;
    END;
END;

(* Newton's method on the polynomial, safeguarded by the bracket (bisection *)
(* when a step leaves it), stopped when the value is within BOUND (nothing  *)
(* more can be known) or after REFINE_ITER steps. C holds exactly one root, *)
(* its end values have opposite signs.                                      *)
FUNCTION BERN_REFINE (CONST C :TBERN; BOUND :REAL) :REAL;
VAR D :TABL;
    A, B, FA, FB, X, FX, DX, XN :REAL;
    FA_POS :BOOLEAN;
    I, K :INTEGER;
BEGIN
  (* DERIVATIVE COEFFICIENTS 12*(C[I+1] - C[I]), DEGREE 11 *)
  FOR I := 0 TO BERN_GRAD - 1 DO
    D[I] := 12.0*(C[I + 1] - C[I]);
  A := 0.0;
  B := 1.0;
  FA_POS := C[0] > 0.0;
  FA := C[0];
  FB := C[BERN_GRAD];
  X := A - FA*(B - A)/(FB - FA);
  IF NOT ((X > A) AND (X < B)) THEN X := 0.5;
  FOR K := 1 TO REFINE_ITER DO
  BEGIN
    FX := BERN_EVAL (C, X);
    IF NOT (ABS (FX) > BOUND) THEN
      BEGIN
        BERN_REFINE := X;
        EXIT;
      END;
    IF (FX > 0.0) = FA_POS THEN A := X ELSE B := X;
    DX := EVAL11 (D, X);
    XN := X - FX/DX;
    IF NOT ((XN > A) AND (XN < B)) THEN XN := 0.5*(A + B);
    IF ABS (XN - X) <= 2.0*EPSILON_D*FMAX_R (ABS (X), MIN_POS_D) THEN
      BEGIN
        BERN_REFINE := XN;
        EXIT;
      END;
    X := XN;
  END;
  BERN_REFINE := X;
END;

(* bernstein.rs classify: what Descartes' rule says of C. ENTSCHIEDEN and   *)
(* ART when decided (Some(kind)); KEINE when the interval holds no root     *)
(* (Err); neither when it must be halved (None).                            *)
PROCEDURE KLASSIFIZIEREN (CONST C :TBERN; BOUND :REAL; SCHMAL :BOOLEAN;
                          VAR KEINE, ENTSCHIEDEN :BOOLEAN; VAR ART :TART);
VAR SMALL, V, I :INTEGER;
    PREV, X :REAL;
BEGIN
  SMALL := 0;
  V := 0;
  PREV := 0.0;
  FOR I := 0 TO BERN_GRAD DO
  BEGIN
    X := C[I];
    IF NOT (ABS (X) > BOUND) THEN
      BEGIN
        INC (SMALL);
        CONTINUE;
      END;
    IF (PREV <> 0.0) AND ((X > 0.0) <> (PREV > 0.0)) THEN INC (V);
    PREV := X;
  END;
  KEINE := FALSE;
  ENTSCHIEDEN := TRUE;
  ART := ART_EINE;
  IF SMALL = BERN_GRAD + 1 THEN ART := ART_OFFEN
  ELSE IF (SMALL = 0) AND (V = 0) THEN
    BEGIN
      KEINE := TRUE;
      ENTSCHIEDEN := FALSE;
    END
  ELSE IF (SMALL = 0) AND (V = 1) THEN ART := ART_EINE
  ELSE IF SCHMAL THEN ART := ART_HAUFEN
  ELSE ENTSCHIEDEN := FALSE;
END;

(* bernstein.rs Pieces::push: adjacent ART_OFFEN pieces are merged          *)
PROCEDURE ANHAENGEN (VAR P :TSTUECKE; CONST S :TSTUECK);
BEGIN
  IF P.LEN > 0 THEN
    WITH P.LISTE[P.LEN] DO
      IF (ART = ART_OFFEN) AND (S.ART = ART_OFFEN) AND (HI = S.LO) THEN
        BEGIN
          HI := S.HI;
          EXIT;
        END;
  IF P.LEN = MAX_STUECKE THEN
    BEGIN
      P.UEBERLAUF := TRUE;
      EXIT;
    END;
  INC (P.LEN);
  P.LISTE[P.LEN] := S;
END;

(* bernstein.rs isolate_within: depth first, left half first, so pieces     *)
(* come out in ascending order; the depth is at most BERN_TIEFE. Rust runs   *)
(* the same visit as a loop over a fixed stack of pending right halves (for  *)
(* a firmware's stack); the recursion here visits in the same order.         *)
PROCEDURE ABSTEIGEN (CONST C :TBERN; LO, HI, BOUND :REAL; TIEFE :INTEGER;
                     VAR P :TSTUECKE);
VAR KEINE, ENTSCHIEDEN :BOOLEAN;
    ART :TART;
    S :TSTUECK;
    MID :REAL;
    L, R :TBERN;
BEGIN
  (* isolate_within returns at the halving beyond the budget: nothing after it *)
  IF P.ABBRUCH THEN EXIT;
  KLASSIFIZIEREN (C, BOUND, (HI - LO < MIN_WIDTH) OR (TIEFE >= BERN_TIEFE),
                  KEINE, ENTSCHIEDEN, ART);
  IF KEINE THEN EXIT;
  IF ENTSCHIEDEN
  THEN
    BEGIN
      S.LO := LO;
      S.HI := HI;
      S.ART := ART;
      IF ART = ART_EINE
      THEN S.WURZEL := LO + (HI - LO)*BERN_REFINE (C, BOUND)
      ELSE S.WURZEL := 0.5*(LO + HI);
      ANHAENGEN (P, S);
    END
  ELSE
    BEGIN
      IF P.TEILUNGEN >= MAX_TEILUNGEN THEN
        BEGIN
          P.UEBERLAUF := TRUE;
          P.ABBRUCH := TRUE;
          EXIT;
        END;
      MID := 0.5*(LO + HI);
      BERN_SPLIT (C, L, R);
      INC (P.TEILUNGEN);
      ABSTEIGEN (L, LO, MID, BOUND, TIEFE + 1, P);
      ABSTEIGEN (R, MID, HI, BOUND, TIEFE + 1, P);
    END;
END;

PROCEDURE BERN_ISOLATE (CONST B :TBERN; BOUND :REAL; VAR P :TSTUECKE);
BEGIN
  P.LEN := 0;
  P.UEBERLAUF := FALSE;
  P.TEILUNGEN := 0;
  P.ABBRUCH := FALSE;
  ABSTEIGEN (B, -1.0, 1.0, BOUND, 0, P);
END;

PROCEDURE KONSTANTE_PRUEFEN (CONST NAME :STRING; X :REAL; BITS :INT64);
TYPE TB = RECORD CASE BOOLEAN OF
       FALSE : (D :REAL);
       TRUE  : (B :INT64);
     END;
VAR U :TB;
BEGIN
  U.D := X;
  IF U.B <> BITS THEN
    BEGIN
      WRITELN (STDERR, 'T35: typed constant ', NAME, ' has the bits $', HEXSTR (U.B, 16),
               ', the Rust value has $', HEXSTR (BITS, 16));
      HALT (3);
    END;
END;

INITIALIZATION
  KONSTANTE_PRUEFEN ('MIN_WIDTH', MIN_WIDTH, $3D70000000000000);
  KONSTANTE_PRUEFEN ('EPSILON_D', EPSILON_D, $3CB0000000000000);
  KONSTANTE_PRUEFEN ('MIN_POS_D', MIN_POS_D, $0010000000000000);
  KONSTANTE_PRUEFEN ('APPLY_ULPS', APPLY_ULPS, $3CFA000000000000);
END.
