(*============================================================================*)
(* t35_golden: the golden driver of the Pascal reference.                     *)
(*                                                                            *)
(*   t35_golden MD.toml vtran|rtran|all IN.csv OUT.csv                        *)
(*                                                                            *)
(* Loads the machine data into KIN 1 (the other slots stay uninitialised),    *)
(* then runs every row of IN.csv through VTRANP35 or RTRANP35 of unit T35     *)
(* and writes OUT.csv. The formats are shared with the Rust CLI               *)
(* (rho3 vtran|rtran) and described in README.md, "Golden files":             *)
(*                                                                            *)
(*   vtran  IN  id,kin,mk1..mkN,rk1..rkN     OUT id,trans_err,iter,rk1..rkN   *)
(*   rtran  IN  id,kin,rk1..rkN,mk1..mkN     OUT id,trans_err,iter,mk1..mkN   *)
(*   all    IN  id,kin,rk1..rkN,mk1..mkN                                      *)
(*              OUT id,trans_err,count,k,cfg,mk1..mkN                         *)
(*                                                                            *)
(* all runs RTRANP35_ALL (unit T35_NEAR, trafo.rs rtran_all): one row per     *)
(* solution k = 1..count, nearest first, cfg its configuration byte (flags    *)
(* in bits 0..2, branch index in bits 3..7); on failure one row with count,   *)
(* k and cfg 0 and the incoming mk.                                           *)
(*                                                                            *)
(* N = 6..20 comes from the header; array elements beyond N are 0. The second *)
(* group of the input is the incoming output array (the old values); on       *)
(* failure it is written back unchanged. iter is 0 for VTRAN and for a failed *)
(* RTRAN, else IK_ITER of the slot. A kin outside -128..127 is not passed     *)
(* as a BYTE: the row gets TRANS_ERR 8 without a call.                        *)
(*                                                                            *)
(* Errors (usage, unreadable files, bad header or field, bad machine data)    *)
(* print a message on stderr and end with exit code 2.                        *)
(*============================================================================*)
PROGRAM T35_GOLDEN;

USES SYSUTILS, MATH, T35, T35_IO, T35_NEAR;

VAR MD_PATH, MODE, IN_PATH, OUT_PATH, LINE, S, HDR_IN, A_NAME, B_NAME :ANSISTRING;
    INFO :TMD_INFO;
    FIN, FOUT :TEXT;
    F :TFELDER;
    N, I, NF, LNO, ROW, CODE, ITER :INTEGER;
    KIN64 :INT64;
    A, B :REALFELD;
    X :REAL;
    IS_V, IS_ALL :BOOLEAN;
    ALLE :TALLE_MK;
    KFG :TALLE_KFG;
    K, NS :INTEGER;
    OUTBUF :ARRAY [0..65535] OF CHAR;

PROCEDURE BAD (CONST WHAT :ANSISTRING);
BEGIN
  FAIL (IN_PATH + ':' + INTTOSTR (LNO) + ': ' + WHAT);
END;

BEGIN
  (* FPC traps FP exceptions by default; the Rust core computes with them    *)
  (* masked (NaN and Inf propagate), and so must the reference.             *)
  SETEXCEPTIONMASK ([EXINVALIDOP, EXDENORMALIZED, EXZERODIVIDE, EXOVERFLOW,
                     EXUNDERFLOW, EXPRECISION]);
  IF PARAMCOUNT <> 4 THEN
    FAIL ('usage: t35_golden MD.toml vtran|rtran|all IN.csv OUT.csv');
  MD_PATH := PARAMSTR (1);
  MODE := PARAMSTR (2);
  IN_PATH := PARAMSTR (3);
  OUT_PATH := PARAMSTR (4);
  IF (MODE <> 'vtran') AND (MODE <> 'rtran') AND (MODE <> 'all') THEN
    FAIL ('t35_golden: mode must be vtran, rtran or all, got "' + MODE + '"');
  IS_V := MODE = 'vtran';
  IS_ALL := MODE = 'all';
  IF IS_V THEN BEGIN A_NAME := 'mk'; B_NAME := 'rk'; END
  ELSE BEGIN A_NAME := 'rk'; B_NAME := 'mk'; END;

  LOAD_MD (MD_PATH, 1, INFO);

  IF NOT FILEEXISTS (IN_PATH) THEN FAIL (IN_PATH + ': not found');
  ASSIGN (FIN, IN_PATH);
  SYSTEM.RESET (FIN);
  LNO := 0;
  (* the header: the first line that is not blank *)
  HDR_IN := '';
  WHILE (HDR_IN = '') AND NOT EOF (FIN) DO
  BEGIN
    READLN (FIN, LINE);
    INC (LNO);
    HDR_IN := TRIM (LINE);
  END;
  IF HDR_IN = '' THEN BAD ('empty file, no header line');
  F := SPLIT_CSV (HDR_IN);
  NF := LENGTH (F);
  N := (NF - 2) DIV 2;
  IF (NF MOD 2 <> 0) OR (N < 6) OR (N > MAX_ACHS) THEN
    BAD ('header: expected id,kin,' + A_NAME + '1..' + A_NAME + 'N,' + B_NAME + '1..'
         + B_NAME + 'N with N = 6..20');
  S := 'id,kin';
  FOR I := 1 TO N DO S := S + ',' + A_NAME + INTTOSTR (I);
  FOR I := 1 TO N DO S := S + ',' + B_NAME + INTTOSTR (I);
  FOR I := 0 TO NF - 1 DO F[I] := TRIM (F[I]);
  LINE := F[0];
  FOR I := 1 TO NF - 1 DO LINE := LINE + ',' + F[I];
  IF LINE <> S THEN BAD ('header: expected ' + S);

  ASSIGN (FOUT, OUT_PATH + '.tmp');
  REWRITE (FOUT);
  SETTEXTBUF (FOUT, OUTBUF);
  IF IS_ALL THEN S := 'id,trans_err,count,k,cfg' ELSE S := 'id,trans_err,iter';
  FOR I := 1 TO N DO S := S + ',' + B_NAME + INTTOSTR (I);
  WRITELN (FOUT, S);

  ROW := 0;
  WHILE NOT EOF (FIN) DO
  BEGIN
    READLN (FIN, LINE);
    INC (LNO);
    LINE := TRIM (LINE);      (* also drops a CR before the LF *)
    IF LINE = '' THEN CONTINUE;
    INC (ROW);
    F := SPLIT_CSV (LINE);
    IF LENGTH (F) <> NF THEN
      BAD ('row ' + INTTOSTR (ROW) + ': expected ' + INTTOSTR (NF) + ' fields, got '
           + INTTOSTR (LENGTH (F)));
    FOR I := 0 TO NF - 1 DO F[I] := TRIM (F[I]);
    IF NOT VALID_ID (F[0]) THEN BAD ('row ' + INTTOSTR (ROW) + ': bad id "' + F[0] + '"');
    IF NOT PARSE_I64 (F[1], KIN64) THEN
      BAD ('row ' + INTTOSTR (ROW) + ': kin: not an integer: "' + F[1] + '"');
    FOR I := 1 TO MAX_ACHS DO BEGIN A[I] := 0.0; B[I] := 0.0; END;
    FOR I := 1 TO N DO
    BEGIN
      IF NOT PARSE_R (F[1 + I], X) THEN
        BAD ('row ' + INTTOSTR (ROW) + ': ' + A_NAME + INTTOSTR (I) + ': not a number: "'
             + F[1 + I] + '"');
      A[I] := X;
      IF NOT PARSE_R (F[1 + N + I], X) THEN
        BAD ('row ' + INTTOSTR (ROW) + ': ' + B_NAME + INTTOSTR (I) + ': not a number: "'
             + F[1 + N + I] + '"');
      B[I] := X;
    END;

    ITER := 0;
    NS := 0;
    IF (KIN64 < -128) OR (KIN64 > 127)
    THEN CODE := TE_KIN                 (* no call: KIN is a BYTE *)
    ELSE IF IS_ALL
      THEN
        BEGIN
          NS := RTRANP35_ALL (A, B, ALLE, KFG, SHORTINT (KIN64));
          CODE := TRANS_ERR;
          IF NS < 0 THEN NS := 0;
        END
    ELSE IF IS_V
      THEN
        BEGIN
          VTRANP35 (A, B, SHORTINT (KIN64));
          CODE := TRANS_ERR;
        END
      ELSE
        BEGIN
          RTRANP35 (A, B, SHORTINT (KIN64));
          CODE := TRANS_ERR;
          IF CODE = 0 THEN ITER := TRAFO_GLOBAL[KIN64].IK_ITER;
        END;

    IF IS_ALL THEN
      BEGIN
        IF NS = 0 THEN
          BEGIN
            S := F[0] + ',' + INTTOSTR (CODE) + ',0,0,0';
            FOR I := 1 TO N DO S := S + ',' + FMT_R (B[I]);
            WRITELN (FOUT, S);
          END;
        FOR K := 1 TO NS DO
        BEGIN
          S := F[0] + ',' + INTTOSTR (CODE) + ',' + INTTOSTR (NS) + ',' + INTTOSTR (K) + ','
               + INTTOSTR (KFG[K]);
          FOR I := 1 TO N DO S := S + ',' + FMT_R (ALLE[K][I]);
          WRITELN (FOUT, S);
        END;
        CONTINUE;
      END;
    S := F[0] + ',' + INTTOSTR (CODE) + ',' + INTTOSTR (ITER);
    FOR I := 1 TO N DO S := S + ',' + FMT_R (B[I]);
    WRITELN (FOUT, S);
  END;
  CLOSE (FIN);
  CLOSE (FOUT);
  IF FILEEXISTS (OUT_PATH) THEN DELETEFILE (OUT_PATH);
  IF NOT RENAMEFILE (OUT_PATH + '.tmp', OUT_PATH) THEN
    FAIL (OUT_PATH + ': cannot rename the output into place');
END.
