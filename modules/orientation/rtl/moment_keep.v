// The second step of the word-length truncation: keep N bits of each magnitude below the
// leading zeros they share, mag * 2^(N - used), which truncates when used > N and zero-fills
// below. One barrel shift; combinational.
`default_nettype none
module moment_keep #(
    parameter integer N  = 8,
    parameter integer MW = 21,
    parameter integer LW = $clog2(MW + 1)
) (
    input  wire [MW-1:0] a,
    input  wire [MW-1:0] b,
    input  wire [LW-1:0] used,
    output wire [N-1:0]  ta,
    output wire [N-1:0]  tb
);
    wire [MW+N-1:0] kept_a = ({{N{1'b0}}, a} << N) >> used;
    wire [MW+N-1:0] kept_b = ({{N{1'b0}}, b} << N) >> used;
    assign ta = kept_a[N-1:0];
    assign tb = kept_b[N-1:0];
endmodule
`default_nettype wire
