/* A block comment at the top,
   spanning lines: #define HIDDEN 1 is not a directive here. */
#include "lib/transform.fxh" // trailing comment after an include

#ifdef HIDDEN
    #error HIDDEN came from inside a comment
#endif

float4 /* inline */ Color = float4(0.1, 0.2, 0.3, 1.0); // trailing

float4 CommentPS() : COLOR0
{
    // return float4(1, 0, 0, 1);
    return Color /* * 2.0 */;
}

technique Comments
{
    pass P0 /* the only pass */
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 CommentPS();
    }
}
